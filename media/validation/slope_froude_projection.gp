set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'slope_froude_projection.png'
set title "Froude number in the control volume, scheme projection"
set xlabel "tau = (t - t_ref) sqrt(g/d), t_ref: incident crest at x = 2 m"
set ylabel "Fr = V / sqrt(g d)"
set grid lc rgb '#dddddd'
set key top left box opaque
set key top right
set arrow from 13.5, graph 0 to 13.5, graph 1 nohead dt 2 lc rgb 'black'
set label 'Ren et al. first peak' at 13.5, graph 0.95 offset 0.5, 0
plot 'slope_froude_projection.dat' index 0 using 1:2 with lines lw 2 title "s = 1/10", \
     'slope_froude_projection.dat' index 1 using 1:2 with lines lw 2 title "s = 1/12", \
     'slope_froude_projection.dat' index 2 using 1:2 with lines lw 2 title "s = 1/15"
