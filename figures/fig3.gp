# A simulated phase diagram at N = 5.42 (the paper's Figure 3 is the
# experiment's): the class and wave period of every step of the ramps of
# Gamma at four f* (below Gamma = 3.5, at three of them, the onset claim's
# ramps), the up leg left of its column and the down leg right of it, with the paper's heuristic lines Gamma_c = pi^2/4, Gamma_c2 =
# (2 pi)^2/6.8, f*_ss = 1/sqrt(8) (f/2) and f*_ss2 = 1/sqrt(2) (f/4), and the
# Figure 1 panels (a)-(h) at their (f*, Gamma).
#
#   gnuplot -e "data='data/phase_diagram'; out='figures/fig3'" figures/fig3.gp
#
# Reads data/diagram.csv (written by `phase_diagram verdict`: ramp, f_star,
# gamma, leg, pattern, period, settled, claim) and fig1/summary.csv (panel, gamma,
# f_star, ...), where fig1 is the Figure 1 folder beside data unless named.
# Writes out.png and out.pdf.

if (!exists("data")) data = 'data/phase_diagram'
if (!exists("fig1")) fig1 = system("dirname '".data."'").'/fig1'
if (!exists("out")) out = 'figures/fig3'
diagram = data.'/diagram.csv'
panels = fig1.'/summary.csv'
# The steps recorded: the lines of diagram.csv but its comments and its header.
steps = system("test -f '".diagram."' && grep -vc '^#' '".diagram."' || echo 1") - 1
# Without a Figure 1 folder the panels are left out (gnuplot warns of the file).
has_panels = system("test -r '".panels."' && echo 1 || echo 0") + 0

gamma_c = pi**2 / 4
gamma_c2 = (2 * pi)**2 / 6.8
fss = 1 / sqrt(8)
fss2 = 1 / sqrt(2)
shift = 0.012   # the legs apart

set datafile separator ','
set xlabel 'f* = f (H/g)^{1/2}'
set ylabel 'Γ'
set xrange [0.15:1.0]
set yrange [1.5:8.0]
set key outside right top box
set grid
set title sprintf("Simulated phase diagram, N = 5.42 (Bizon et al. 1998, Fig. 3; %s, %d step%s)", data, steps, steps == 1 ? "" : "s") noenhanced

set arrow 1 from graph 0, first gamma_c to graph 1, first gamma_c nohead dt 2 lc rgb 'black'
set arrow 2 from graph 0, first gamma_c2 to graph 1, first gamma_c2 nohead dt 2 lc rgb 'black'
set arrow 3 from first fss, first gamma_c to first fss, first gamma_c2 nohead dt 3 lc rgb 'blue'
set arrow 4 from first fss2, first gamma_c2 to first fss2, graph 1 nohead dt 3 lc rgb 'red'
set label 1 'Γ_c' at graph 1.01, first gamma_c left
set label 2 'Γ_{c2}' at graph 1.01, first gamma_c2 left
set label 3 'f*_{ss}' at first fss, first gamma_c - 0.25 center tc rgb 'blue'
set label 4 'f*_{ss2}' at first fss2, graph 0.97 center tc rgb 'red'

# The step's x: its column, the up leg left and the down leg right.
x(f, leg) = f + (leg eq 'up' ? -shift : shift)
# One class at one period; NaN elsewhere.
is(cls, per) = (strcol(5) eq cls && strcol(6) eq per)
px(cls, per) = is(cls, per) ? x($2, strcol(4)) : NaN

set style line 1 lc rgb '#1f5fbf' pt 5 ps 1.3  # f/2
set style line 2 lc rgb '#c0392b' pt 5 ps 1.3  # f/4
set style line 3 lc rgb '#7f7f7f' pt 6 ps 1.1  # flat
set style line 4 lc rgb '#7f7f7f' pt 2 ps 1.1  # disordered
set style line 5 lc rgb '#2e8b57' pt 4 ps 1.1  # a pattern at another period (f) or none found

do for [ext in "png pdf"] {
  if (ext eq "png") { set terminal pngcairo size 1100,750 enhanced font ',11' } \
  else { set terminal pdfcairo size 11in,7.5in enhanced font ',11' }
  set output out.'.'.ext
  if (steps > 0) {
    plot diagram using (px('squares', 'f/2')):3 with points ls 1 pt 5 title 'squares f/2', \
         '' using (px('stripes', 'f/2')):3 with points ls 1 pt 11 title 'stripes f/2', \
         '' using (px('hexagons', 'f/2')):3 with points ls 1 pt 9 title 'hexagons f/2', \
         '' using (px('squares', 'f/4')):3 with points ls 2 pt 5 title 'squares f/4', \
         '' using (px('stripes', 'f/4')):3 with points ls 2 pt 11 title 'stripes f/4', \
         '' using (px('hexagons', 'f/4')):3 with points ls 2 pt 9 title 'hexagons f/4', \
         '' using ((strcol(5) eq 'stripes' || strcol(5) eq 'squares' || strcol(5) eq 'hexagons') && \
                   strcol(6) ne 'f/2' && strcol(6) ne 'f/4' ? x($2, strcol(4)) : NaN):3 \
            with points ls 5 title 'pattern, other period', \
         '' using (strcol(5) eq 'flat' ? x($2, strcol(4)) : NaN):3 with points ls 3 title 'flat', \
         '' using (strcol(5) eq 'disordered' ? x($2, strcol(4)) : NaN):3 with points ls 4 title 'disordered', \
         panels using 3:2:(sprintf('(%s)', strcol(1))) every ::1 with labels point pt 7 ps 0.5 \
            offset 0,1 font ',12' title 'Fig. 1 panels'
  } else {
    if (has_panels) {
      plot panels using 3:2:(sprintf('(%s)', strcol(1))) every ::1 with labels point pt 7 ps 0.5 offset 0,1 \
           font ',12' title 'Fig. 1 panels (no ramps recorded yet)'
    } else {
      plot NaN title 'no ramps recorded yet'
    }
  }
}
