#include "apps/intent/intent_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "apps/abstraction_plot.hpp"

namespace discern::apps::intent {

GnuplotFigure figureOne(const IntentRun& run, std::size_t n) {
  const int left = static_cast<int>(Intent::Left);
  const FunctionModel& fc = run.functions[left].p_y;
  std::vector<double> lo, hi;
  fc.raw.inputRange(lo, hi);
  const std::vector<double> fixed = medianInputs(fc.raw);
  const SliceCurve c = evaluateSlice(fc.pwa[n], *fc.data.bounds, 0, fixed, lo[0], hi[0], 600);
  GnuplotFigure f = sliceFigure("fig1",
                                fmt::format("Fig. 1: f^c of Model I (left lane change), N = {}, slice at v_x = {:.2f} "
                                            "m/s, v_y = {:.2f} m/s",
                                            run.options.regions[n], fixed[1], fixed[2]),
                                "p_x (m)", "p_y (m)", c, fc.raw);
  if (!run.options.compare_paper) return f;
  // The paper's variant (sigma of Prop. 2, fixed pieces) on the same slice, drawn behind.
  const FunctionModel& pc = run.paper_functions[left].p_y;
  const SliceCurve old = evaluateSlice(pc.pwa[n], *pc.data.bounds, 0, fixed, lo[0], hi[0], 600);
  f.data.push_back({"fig1_paper_slice.dat", sliceDataText(old, "p_x (m)")});
  const std::string band = "plot " + gnuplotQuote("fig1_slice.dat");
  f.plot.replace(f.plot.find(band), band.size(),
                 "plot " + gnuplotQuote("fig1_paper_slice.dat") +
                     " using 1:4:5 with filledcurves fc rgb '#fdd0a2' fs transparent solid 0.5 title "
                     "'band, paper (sigma of Prop. 2, fixed pieces)', \\\n     " + gnuplotQuote("fig1_slice.dat"));
  return f;
}

GnuplotFigure figureTwo(const IntentRun& run, std::size_t n) {
  GnuplotFigure f;
  f.stem = "fig2";
  f.width = 1400;
  f.height = 800;
  std::string plot = "set multiplot layout 2,3 title " +
                     gnuplotQuote(fmt::format("Fig. 2: test trajectories with their model's f^c band (N = {}) "
                                              "and the flags of Alg. 4", run.options.regions[n])) +
                     "\nset grid\nset datafile missing 'nan'\n";
  const double dt = run.dt;
  for (int i = 0; i < kIntents; ++i) {
    const OnlineTrace& tr = run.online[i];
    const IntentWindow& w = run.windows[tr.window];
    const FunctionModel& fc = run.functions[i].p_y;
    std::string traj = "# t p_y f_lo_pwa f_up_pwa (model " + std::string(intentModel(tr.intent)) + ")\n";
    for (std::size_t t = 0; t < w.x.size(); ++t) {
      const double z[3] = {w.x[t][kPx], w.x[t][kVx], w.x[t][kVy]};  // the inputs kFcInputs
      double l = NAN, u = NAN;
      if (!fc.pwa[n].evaluateRaw(z, l, u)) l = u = NAN;
      traj += fmt::format("{:.6g} {:.17g} {:.17g} {:.17g}\n", t * dt, w.x[t][kPy], l, u);
    }
    const std::string tf = fmt::format("fig2_trajectory_{}.dat", intentName(tr.intent));
    f.data.push_back({tf, traj});
    plot += "set title " + gnuplotQuote(fmt::format("Model {} ({}) test trajectory", intentModel(tr.intent),
                                                    intentTitle(tr.intent))) +
            "\nset xlabel 't (s)'\nset ylabel 'p_y (m)'\nset key bottom right\n" + "plot " + gnuplotQuote(tf) +
            " using 1:3:4 with filledcurves fc rgb '#9ecae1' fs transparent solid 0.5 title 'f^c band', " +
            gnuplotQuote(tf) + " using 1:2 with lines lw 2 lc rgb '#08519c' title 'p_y'\n";
  }
  for (int i = 0; i < kIntents; ++i) {
    const OnlineTrace& tr = run.online[i];
    const auto& flags = tr.result[n].flags;
    std::string text = "# t flag_I flag_II flag_III (test trajectory of model " + std::string(intentModel(tr.intent)) + ")\n";
    const std::size_t steps = flags.empty() ? 0 : flags[0].size();
    for (std::size_t t = 0; t < steps; ++t)
      text += fmt::format("{:.6g} {} {} {}\n", t * dt, flags[0][t], flags[1][t], flags[2][t]);
    const std::string ff = fmt::format("fig2_flags_{}.dat", intentName(tr.intent));
    f.data.push_back({ff, text});
    plot += "set title " + gnuplotQuote(fmt::format("flags, test trajectory of Model {}", intentModel(tr.intent))) +
            "\nset xlabel 't (s)'\nset ylabel 'flag'\nset yrange [-0.1:1.3]\nset key top right\n" + "plot " +
            gnuplotQuote(ff) + " using 1:($2+0.04) with steps lw 2 title 'Flag I', " + gnuplotQuote(ff) +
            " using 1:3 with steps lw 2 title 'Flag II', " + gnuplotQuote(ff) +
            " using 1:($4-0.04) with steps lw 2 title 'Flag III'\nset autoscale y\n";
  }
  f.plot = plot + "unset multiplot";
  return f;
}

GnuplotFigure figureThree(const IntentRun& run) {
  GnuplotFigure f;
  f.stem = "fig3";
  f.width = 1000;
  f.height = 900;
  std::string text = "# budget regions band_ratio_mean band_ratio_max T_I_II T_II_III T_I_III detect_cpu_s abstraction_s\n";
  for (const TradeoffRow& r : run.tradeoff) {
    text += fmt::format("{} {} {:.6g} {:.6g}", r.budget, r.regions, r.ratio_mean, r.ratio_max);
    for (const auto& d : r.detect) text += d.detected ? fmt::format(" {}", d.T) : std::string(" nan");
    text += fmt::format(" {:.6g} {:.6g}\n", r.detect_seconds, r.abstraction_seconds);
  }
  f.data.push_back({"fig3.dat", text});
  const std::string dat = gnuplotQuote("fig3.dat");
  f.plot = "set multiplot layout 2,1 title " +
           gnuplotQuote("Fig. 3: accuracy, computation and detection time over region budgets") +
           "\nset grid\nset datafile missing 'nan'\nset logscale x 2\nset xlabel 'region budget per function'\n"
           "set ylabel 'T (steps)'\nset y2label 'CPU time (s)'\nset y2tics\nset ytics nomirror\nset key outside right top\n"
           "plot " + dat + " using 1:5 with linespoints lw 2 pt 7 title 'T I&II', " + dat +
           " using 1:6 with linespoints lw 2 pt 5 title 'T II&III', " + dat +
           " using 1:7 with linespoints lw 2 pt 9 title 'T I&III', " + dat +
           " using 1:8 axes x1y2 with linespoints lw 2 dt 2 lc rgb '#636363' title 'detection CPU (s)', " + dat +
           " using 1:9 axes x1y2 with linespoints lw 1 dt 3 lc rgb '#969696' title 'abstraction (s)'\n"
           "unset y2tics\nunset y2label\nset ylabel 'band / f_D band (training points)'\n"
           "plot " + dat + " using 1:3 with linespoints lw 2 pt 7 title 'mean over the 9 functions', " + dat +
           " using 1:4 with linespoints lw 2 pt 5 title 'largest'\nunset multiplot";
  return f;
}

}  // namespace discern::apps::intent
