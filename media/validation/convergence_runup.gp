set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'convergence_runup.png'
set title "Speed against error: R/d, runup"
set xlabel "wall time [s]"
set ylabel "|error| [%]"
set grid lc rgb '#dddddd'
set key top left box opaque
set logscale xy
set key top right
plot 'convergence_runup.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title "paper, 4 ppc", \
     'convergence_runup.dat' index 1 using 1:2 with linespoints lw 2 pt 7 title "paper, 9 ppc", \
     'convergence_runup.dat' index 2 using 1:2 with linespoints lw 2 pt 7 title "paper/f32, 4 ppc", \
     'convergence_runup.dat' index 3 using 1:2 with linespoints lw 2 pt 7 title "paper/f32, 9 ppc", \
     'convergence_runup.dat' index 4 using 1:2 with linespoints lw 2 pt 7 title "projection, 4 ppc", \
     'convergence_runup.dat' index 5 using 1:2 with linespoints lw 2 pt 7 title "projection, 9 ppc", \
     'convergence_runup.dat' index 6 using 1:2 with linespoints lw 2 pt 7 title "projection/f32, 4 ppc", \
     'convergence_runup.dat' index 7 using 1:2 with linespoints lw 2 pt 7 title "projection/f32, 9 ppc", \
     'convergence_runup.dat' index 8 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "Pareto front"
