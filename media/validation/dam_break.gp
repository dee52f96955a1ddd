set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'
set output 'dam_break.png'
set title "Dam-break surge front"
set xlabel "T = t sqrt(2g/a)"
set ylabel "Z = x_front / a"
set grid lc rgb '#dddddd'
set key top left box opaque
set xrange [0:4]
set yrange [0:6]
plot 'dam_break.dat' index 0 using 1:2 with points pt 7 ps 1.4 lc rgb 'black' title "Martin & Moyce Table 2", \
     'dam_break.dat' index 1 using 1:2 with points pt 6 ps 1.2 lc rgb '#666666' title "Martin & Moyce Fig. 3 (a = 2.25 in)", \
     'dam_break.dat' index 2 using 1:2 with lines lw 2 title "flume, paper", \
     'dam_break.dat' index 3 using 1:2 with lines lw 2 title "flume, apic", \
     'dam_break.dat' index 4 using 1:2 with lines lw 2 title "flume, projection"
