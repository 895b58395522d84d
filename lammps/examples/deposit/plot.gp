# The deposition example (run.sh): where the energy went against time, from deposit.csv (the
# columns of in.deposit), and a side view (x, z) of the final positions from deposit.dump,
# coloured by type, the agglomerate's spheres (IDs > n_deposit) outlined. Writes deposit.png.
#   gnuplot -e "datadir='.'; outdir='.'; n_deposit=200; title='...'" plot.gp
if (!exists("datadir")) datadir = "."
if (!exists("outdir")) outdir = "."
if (!exists("n_deposit")) n_deposit = 200
if (!exists("title")) title = "deposition, then an agglomerate"
set encoding utf8
csv = datadir."/deposit.csv"
dump = datadir."/deposit.dump"
set terminal pngcairo size 1000,1100 enhanced font "DejaVu Sans,12"
set output outdir."/deposit.png"
set multiplot layout 2,1 title title
set grid lc rgb "#e4e4e4"
set datafile separator comma
set datafile columnheaders
set xlabel "time [µs]"
set ylabel "energy [J]"
set key top right
W_friction(c) = column(5) + column(6) + column(7) + column(8) + column(9)
plot csv using ($1*1e6):2 with lines lw 2 lc rgb "#1f77b4" title "kinetic (translation + rotation)", \
     csv using ($1*1e6):4 with lines lw 2 lc rgb "#d62728" title "Tsuji damping, pairs", \
     csv using ($1*1e6):10 with lines lw 2 lc rgb "#9467bd" title "Tsuji damping, wall", \
     csv using ($1*1e6):(W_friction(0)) with lines lw 2 lc rgb "#2ca02c" title "tangential + rolling works", \
     csv using ($1*1e6):13 with lines lw 2 lc rgb "#8c564b" title "plastic work, pairs", \
     csv using ($1*1e6):14 with lines lw 2 lc rgb "#e377c2" title "adhesive work, pairs (ended contacts)"
set datafile separator whitespace
unset datafile columnheaders
set xlabel "x [µm]"
set ylabel "z [µm]"
set title "side view (x, z) at the end"
set size ratio -1
set key outside right
unset grid
plot dump every ::9 using ($1 <= n_deposit && $2 == 1 ? $4*1e6 : 1/0):($6*1e6):($3*1e6) with circles lc rgb "#1f77b4" fs transparent solid 0.5 noborder title "type 1 (silica)", \
     dump every ::9 using ($1 <= n_deposit && $2 == 2 ? $4*1e6 : 1/0):($6*1e6):($3*1e6) with circles lc rgb "#ff7f0e" fs transparent solid 0.5 noborder title "type 2 (made up)", \
     dump every ::9 using ($1 > n_deposit ? $4*1e6 : 1/0):($6*1e6):($3*1e6) with circles lc rgb "#d62728" fs solid 0.9 border lc rgb "black" title "agglomerate (silica)"
unset multiplot
