set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'flat_gauges_projection.png'
set title "Gauges against third-order theory (exact piston, calibrated at G1, 9 points per cell, dx = 0.02 m)"
set xlabel "t [s]"
set ylabel "eta / d"
set grid lc rgb '#dddddd'
set key top left box opaque
set yrange [-0.1:0.6]
plot 'flat_gauges_projection.dat' index 0 using 1:2 with lines lw 2 title "G1 flume", \
     'flat_gauges_projection.dat' index 1 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "G1 third order", \
     'flat_gauges_projection.dat' index 2 using 1:2 with lines lw 2 title "G2 flume", \
     'flat_gauges_projection.dat' index 3 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "G2 third order", \
     'flat_gauges_projection.dat' index 4 using 1:2 with lines lw 2 title "G3 flume", \
     'flat_gauges_projection.dat' index 5 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "G3 third order", \
     'flat_gauges_projection.dat' index 6 using 1:2 with lines lw 2 title "G4 flume", \
     'flat_gauges_projection.dat' index 7 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "G4 third order"
