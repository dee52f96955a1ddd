set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'overtopping.png'
set title "Overtopped volume against the crest's freeboard (H/d = 0.3)"
set xlabel "Rc [m]"
set ylabel "volume [1e-3 m^3/m]"
set grid lc rgb '#dddddd'
set key top left box opaque
set key top right
plot 'overtopping.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title "paper", \
     'overtopping.dat' index 1 using 1:2 with linespoints lw 2 pt 7 title "projection"
