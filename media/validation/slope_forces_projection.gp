set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'slope_forces_projection.png'
set title "Seawall force, scheme projection"
set xlabel "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = 2 m"
set ylabel "F / (rho g d^2)"
set grid lc rgb '#dddddd'
set key top left box opaque
set key top right
plot 'slope_forces_projection.dat' index 0 using 1:2 with lines lw 2 title "s = 1/10", \
     'slope_forces_projection.dat' index 1 using 1:2 with lines lw 2 title "s = 1/12", \
     'slope_forces_projection.dat' index 2 using 1:2 with lines lw 2 title "s = 1/15"
