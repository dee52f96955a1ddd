set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'bodies_debris_force_projection.png'
set title "Seawall force, H/d = 0.4, with and without the block, scheme projection"
set xlabel "t [s]"
set ylabel "Fx [N/m]"
set grid lc rgb '#dddddd'
set key top left box opaque
set key top left
plot 'bodies_debris_force_projection.dat' index 0 using 1:2 with lines lw 1.5 title "dx 0.02, with block", \
     'bodies_debris_force_projection.dat' index 1 using 1:2 with lines lw 1.5 dt 2 title "dx 0.02, bare wall", \
     'bodies_debris_force_projection.dat' index 2 using 1:2 with lines lw 1.5 title "dx 0.01, with block", \
     'bodies_debris_force_projection.dat' index 3 using 1:2 with lines lw 1.5 dt 2 title "dx 0.01, bare wall"
