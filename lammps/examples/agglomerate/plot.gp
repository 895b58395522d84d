# The agglomerate impacts of run.sh: fragments, mean coordination number and where the
# kinetic energy went, against time, for each impact velocity. Reads agglomerate_v*.csv
# (columns of in.agglomerate) from datadir, writes agglomerate.png to outdir.
#   gnuplot -e "datadir='.'; outdir='.'; velocities='1 5'" plot.gp
if (!exists("datadir")) datadir = "."
if (!exists("outdir")) outdir = "."
if (!exists("velocities")) velocities = "1 5"
set encoding utf8
set datafile separator comma
set datafile columnheaders
file(v) = sprintf("%s/agglomerate_v%s.csv", datadir, v)
E_in(v) = 0.5 * 300 * 1.8e-15 * v * v
colour(i) = word("#1f77b4 #d62728 #2ca02c #9467bd", i)
set terminal pngcairo size 1000,1100 enhanced font "DejaVu Sans,12"
set output outdir."/agglomerate.png"
set multiplot layout 3,1 title "300 adhesive silica spheres (R = 0.6 µm, p_f = 500 MPa, α_d = 0.35) hit a frozen bed: pair\\_style microimpact, 2 MPI ranks"
set grid lc rgb "#e4e4e4"
set key top left
set xrange [0:*]
set format x ""
set ylabel "fragments"
plot for [i=1:words(velocities)] file(word(velocities, i)) using ($1*1e6):2 with lines lw 2 lc rgb colour(i) \
     title sprintf("v_0 = %s m/s", word(velocities, i))
set ylabel "mean coordination number"
set key bottom left
plot for [i=1:words(velocities)] file(word(velocities, i)) using ($1*1e6):3 with lines lw 2 lc rgb colour(i) \
     title sprintf("v_0 = %s m/s", word(velocities, i))
set format x "%g"
set xlabel "time [µs] (the agglomerate's lowest sphere starts 5 nm above the bed)"
set ylabel "fraction of the kinetic energy E_{in}"
set yrange [0:1.3]
set ytics 0, 0.2, 1
set key top right maxrows 3 spacing 1.0 samplen 3
plot for [i=1:words(velocities)] file(word(velocities, i)) \
       using ($1*1e6):($4/E_in(real(word(velocities, i))))  with lines lw 2 lc rgb colour(i) dt 1 \
       title sprintf("%s m/s: kinetic", word(velocities, i)), \
     for [i=1:words(velocities)] file(word(velocities, i)) \
       using ($1*1e6):($5/E_in(real(word(velocities, i)))) with lines lw 2 lc rgb colour(i) dt 2 \
       title sprintf("%s m/s: Tsuji damping", word(velocities, i)), \
     for [i=1:words(velocities)] file(word(velocities, i)) \
       using ($1*1e6):((E_in(real(word(velocities, i))) - $4 - $5)/E_in(real(word(velocities, i)))) \
       with lines lw 2 lc rgb colour(i) dt 3 title sprintf("%s m/s: contacts (plastic, adhesive, stored)", word(velocities, i))
unset multiplot
