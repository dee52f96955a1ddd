set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'bodies_debris_gap.png'
set title "The block's gap to the wall, scheme paper"
set xlabel "t [s]"
set ylabel "gap [mm]"
set grid lc rgb '#dddddd'
set key top left box opaque
set key bottom left
plot 'bodies_debris_gap.dat' index 0 using 1:2 with lines lw 2 title "dx 0.02 m", \
     'bodies_debris_gap.dat' index 1 using 1:2 with lines lw 2 title "dx 0.01 m"
