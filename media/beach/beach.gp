set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'beach.png'
set title "Run-up on the 1:19.85 beach (Synolakis 1987)"
set xlabel "H/d"
set ylabel "R/d"
set grid lc rgb '#dddddd'
set key top left box opaque
set key top left
plot 'beach.dat' index 0 using 1:2 with points pt 6 ps 1.2 lc rgb 'gray40' title "laboratory (Synolakis 1987)", \
     'beach.dat' index 1 using 1:2 with lines dt 2 lw 1.5 lc rgb 'black' title "fit to the breaking runs", \
     'beach.dat' index 2 using 1:2 with linespoints lw 2 pt 7 title "projection"
