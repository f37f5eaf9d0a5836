# Figure 4 of Bizon et al. (1998): the trajectory of the layer bottom beside the
# plate, f/2 from Figure 1 (a) over 2 drive cycles and f/4 from (g) over 4.
#
#   gnuplot -e "data='data/fig4'; out='figures/fig4'" figures/fig4.gp
#
# Reads, as written by experiments/fig4 (docs/figures.md, "Figure 4: the layer's flights, t_d and t_g"):
#   trace_a.dat, trace_g.dat      t/T (from a cycle boundary), time, plate_height, layer_bottom (D), ...
#   flights_a.dat, flights_g.dat  per flight: collision t/T and height, apogee t/T and height, next collision
#   tgtd.csv                      the measured t_d/T, t_g/T (means and standard deviations over the trace),
#                                 and t_d/T at contact gaps 0.01 D and 0.1 D (model/observe/layer_flight.hpp)
# Plate: solid line; layer bottom (1st percentile of sphere bottoms): points on a
# thin line; collisions found: filled circles; apogees: open triangles. A panel
# whose trace is missing is an empty frame titled "not run". Writes out.png, out.pdf.

if (!exists("data")) data = 'data/fig4'
if (!exists("out")) out = 'figures/fig4'
set encoding utf8

readable(f) = int(system(sprintf("[ -r '%s' ] && echo 1 || echo 0", f)))

panels = "a g"
labels = "f/2 f/4"
cycles = "2 4"

table = data.'/tgtd.csv'
have_table = readable(table) && int(system(sprintf("awk 'END{print NR}' '%s'", table))) > 1

array TITLE[2]
set datafile separator ','
set datafile columnheaders
do for [i = 1:2] {
  P = word(panels, i)
  TITLE[i] = sprintf("(%s) %s: not run", P, word(labels, i))
  if (readable(data.'/trace_'.P.'.dat')) {
    TITLE[i] = sprintf("(%s) %s: no row in tgtd.csv", P, word(labels, i))
    if (have_table) {
      found = 0
      stats table using (strcol('panel') eq P ? (found = 1, G = column('gamma'), NF = column('flights'), \
            TD = strcol('td_over_T'), TDS = strcol('td_std'), TG = strcol('tg_over_T'), TGS = strcol('tg_std'), \
            PER = strcol('periods_between_collisions'), PTD = column('paper_td_over_T'), \
            PTG = column('paper_tg_over_T'), LO = strcol('td_over_T_contact_gap_0.01'), \
            HI = strcol('td_over_T_contact_gap_0.1'), 0) : 0) nooutput
      if (found && NF > 0) {
        TITLE[i] = sprintf("(%s) %s, Γ = %.2f: t_d/T = %.3f ± %.3f, t_g/T = %.3f ± %.3f (paper: %.2g, %.2g)\n" \
                           ."%d flights, %.2f periods between collisions; t_d/T = %.3f … %.3f for contact gap 0.01 … 0.1 D", \
                           P, word(labels, i), G, real(TD), real(TDS), real(TG), real(TGS), PTD, PTG, NF, real(PER), \
                           real(LO), real(HI))
      }
      if (found && NF == 0) { TITLE[i] = sprintf("(%s) %s, Γ = %.2f: no complete flight found", P, word(labels, i), G) }
    }
  }
}
set datafile separator whitespace
set datafile nocolumnheaders

outdir = system(sprintf("dirname '%s'", out))
system(sprintf("mkdir -p '%s'", outdir))

has_cairo_png = strstrt(GPVAL_TERMINALS, " pngcairo ") > 0
has_cairo_pdf = strstrt(GPVAL_TERMINALS, " pdfcairo ") > 0

KEY = "set key top center horizontal samplen 2 width 1 box opaque"
eval KEY
set offsets 0, 0, graph 0.22, graph 0.04   # room for the key above the curves
set xlabel "t / T"
set ylabel "height (D)"
set grid xtics lc rgb "#dddddd"
set mxtics 4

do for [kind in "png pdf"] {
  if (kind eq "png") {
    if (has_cairo_png) { set terminal pngcairo size 1400,1000 font "Sans,12" noenhanced } \
    else { set terminal png size 1400,1000 noenhanced }
  } else {
    if (!has_cairo_pdf) { print "fig4.gp: no pdfcairo terminal; ".out.".pdf not written"; continue }
    set terminal pdfcairo size 11in,8in font "Sans,11" noenhanced
  }
  set output out.'.'.kind
  set multiplot layout 2,1 title "Layer bottom and plate (Bizon et al. 1998, Fig. 4; ".data.")"
  do for [i = 1:2] {
    P = word(panels, i)
    trace = data.'/trace_'.P.'.dat'
    flights = data.'/flights_'.P.'.dat'
    set title TITLE[i]
    set xrange [0:int(word(cycles, i))]
    set xtics 0.5
    if (!readable(trace)) {
      set yrange [0:1]
      unset key
      plot NaN notitle
      set autoscale y
      eval KEY
    } else {
      if (readable(flights)) {
        plot trace using 1:3 with lines lw 2.5 lc rgb "black" title "plate", \
             trace using 1:4 with linespoints lw 1 pt 7 ps 0.45 lc rgb "#1f5fbf" title "layer bottom", \
             flights using 1:2 with points pt 7 ps 1.6 lc rgb "#d62728" title "collision", \
             flights using 5:6 with points pt 7 ps 1.6 lc rgb "#d62728" notitle, \
             flights using 3:4 with points pt 8 ps 1.8 lw 2 lc rgb "#2ca02c" title "apogee"
      } else {
        plot trace using 1:3 with lines lw 2.5 lc rgb "black" title "plate", \
             trace using 1:4 with linespoints lw 1 pt 7 ps 0.45 lc rgb "#1f5fbf" title "layer bottom"
      }
    }
  }
  unset multiplot
  set output
  print "wrote ".out.'.'.kind
}
