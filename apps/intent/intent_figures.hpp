#pragma once
/// \file intent_figures.hpp
/// The figures of the intent pipeline, drawn with gnuplot (apps/gnuplot.hpp):
///   Fig. 1: the abstraction of f^c of Model I against p_x (a slice at the median v_x, v_y of
///           the data): data points, f_up_D / f_lo_D, the piecewise-affine band, and behind it
///           the band of the paper's variant (sigma of Prop. 2, fixed pieces) when computed;
///   Fig. 2: top, the test trajectory of each intent (p_y against t) with its own model's f^c
///           band along the trajectory; bottom, the flag of each model over time (Alg. 4);
///   Fig. 3: the trade-off over region budgets (intent_tradeoff.hpp): top, T of each pair and
///           the detection CPU time against the regions; bottom, the band ratio against them.
#include <string>
#include <vector>

#include "apps/gnuplot.hpp"
#include "apps/intent/intent_pipeline.hpp"

namespace discern::apps::intent {

GnuplotFigure figureOne(const IntentRun& run, std::size_t regions_index);
GnuplotFigure figureTwo(const IntentRun& run, std::size_t regions_index);
GnuplotFigure figureThree(const IntentRun& run);

}  // namespace discern::apps::intent
