set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'convergence_impact_history.png'
set title "Speed against error: RMS of F - F_exact over tau in [-3, 3], aligned at maximum run-up [% of the exact peak], impact_history"
set xlabel "wall time [s]"
set ylabel "|error| [%]"
set grid lc rgb '#dddddd'
set key top left box opaque
set logscale xy
set key top right
plot 'convergence_impact_history.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title "paper, 4 ppc", \
     'convergence_impact_history.dat' index 1 using 1:2 with linespoints lw 2 pt 7 title "paper, 9 ppc", \
     'convergence_impact_history.dat' index 2 using 1:2 with linespoints lw 2 pt 7 title "paper/f32, 4 ppc", \
     'convergence_impact_history.dat' index 3 using 1:2 with linespoints lw 2 pt 7 title "paper/f32, 9 ppc", \
     'convergence_impact_history.dat' index 4 using 1:2 with linespoints lw 2 pt 7 title "projection, 4 ppc", \
     'convergence_impact_history.dat' index 5 using 1:2 with linespoints lw 2 pt 7 title "projection, 9 ppc", \
     'convergence_impact_history.dat' index 6 using 1:2 with linespoints lw 2 pt 7 title "projection/f32, 4 ppc", \
     'convergence_impact_history.dat' index 7 using 1:2 with linespoints lw 2 pt 7 title "projection/f32, 9 ppc", \
     'convergence_impact_history.dat' index 8 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "Pareto front"
