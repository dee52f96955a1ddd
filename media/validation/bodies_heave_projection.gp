set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'bodies_heave_projection.png'
set title "Free heave decay of the floating box (density 500), scheme projection"
set xlabel "t [s]"
set ylabel "z - z_eq (Archimedes) [mm]"
set grid lc rgb '#dddddd'
set key top left box opaque
set key bottom right
plot 'bodies_heave_projection.dat' index 0 using 1:2 with lines lw 3 lc rgb 'black' title "linear theory (Cummins)", \
     'bodies_heave_projection.dat' index 1 using 1:2 with lines lw 1.5 title "flume, dx 0.02 m", \
     'bodies_heave_projection.dat' index 2 using 1:2 with lines lw 1.5 title "flume, dx 0.01 m"
