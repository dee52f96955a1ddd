set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'convergence_bodies.png'
set title "Speed against error: draft error of a box of density 500 [%], bodies"
set xlabel "wall time [s]"
set ylabel "|error| [%]"
set grid lc rgb '#dddddd'
set key top left box opaque
set logscale xy
set key top right
plot 'convergence_bodies.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title "paper, 4 ppc", \
     'convergence_bodies.dat' index 1 using 1:2 with linespoints lw 2 pt 7 title "paper, 9 ppc", \
     'convergence_bodies.dat' index 2 using 1:2 with linespoints lw 2 pt 7 title "projection, 4 ppc", \
     'convergence_bodies.dat' index 3 using 1:2 with linespoints lw 2 pt 7 title "projection, 9 ppc", \
     'convergence_bodies.dat' index 4 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "Pareto front"
