# fig1: gnuplot -e "term='pngcairo'; out='fig1.png'" fig1.gp
if (!exists('term')) term = 'pngcairo'
if (!exists('out')) out = 'fig1.png'
set terminal term size 1000,650
set termoption noenhanced
set output out
set title 'Fig. 1: f^c of Model I (left lane change), N = 4, slice at v_x = 30.14 m/s, v_y = 0.27 m/s' noenhanced
set xlabel 'p_x (m)' noenhanced
set ylabel 'p_y (m)' noenhanced
set key outside right top
set grid
set datafile missing 'nan'
plot 'fig1_slice.dat' using 1:4:5 with filledcurves fc rgb '#9ecae1' fs transparent solid 0.5 title 'piecewise-affine band', \
     'fig1_points.dat' using 1:2 with points pt 7 ps 0.3 lc rgb '#636363' title 'data (projected)', \
     'fig1_slice.dat' using 1:3 with lines lw 1.5 lc rgb '#d62728' title 'f_up_D', \
     'fig1_slice.dat' using 1:2 with lines lw 1.5 lc rgb '#2ca02c' title 'f_lo_D'
unset output
