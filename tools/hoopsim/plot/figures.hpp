#pragma once
// The paper's two figures, drawn from a `hoopsim trials` run:
//   Fig. 9, where every crossed trial crossed the hoop's plane, coloured by outcome;
//   Fig. 10, one trial from the side: every flown plan, the hoop prediction each was made for,
//   and the true paths of the quad and the hoop;
// and a sweep's clean rate and mean error against the swept value.

#include <array>
#include <string>
#include <vector>

#include "core/sim/scenario.hpp"
#include "core/sim/trial_recording.hpp"
#include "core/sim/trial_result.hpp"
#include "tools/hoopsim/plot/axes.hpp"
#include "tools/hoopsim/plot/cairo_canvas.hpp"
#include "tools/hoopsim/plot/figure.hpp"
#include "tools/hoopsim/sweep.hpp"
#include "tools/hoopsim/trial_report.hpp"

namespace hoop::plot {

// The figures' file names without the extension (.png or .svg: figure_files.hpp).
inline constexpr const char* kCrossingsStem = "fig9_crossings";
inline constexpr const char* kReplansStem = "fig10_replans";
inline constexpr const char* kSweepStem = "sweep";

// Fig. 9: crossing points in the hoop's plane (across, up) in cm, with the ring and the circle
// inside which the quad's centre passes without touching it.
Figure crossings_figure(const sim::Scenario& scenario, const std::vector<sim::TrialResult>& trials,
                        const tools::RunStatistics& stats);

// Fig. 10: trial `trial` seen from the side, its horizontal axis along start -> goal.
Figure replans_figure(const sim::Scenario& scenario, const sim::TrialResult& trial,
                      const sim::TrialRecording& recording);

// A sweep (hoopsim trials --sweep): the clean rate (%) above, the mean crossing error (cm) of
// the trials that crossed below, both against the swept value; a value with no crossing has no
// error point.
Figure sweep_figure(const std::string& scenario, const tools::SweepSpec& spec,
                    const std::vector<tools::SweepRow>& rows);

// Where each figure puts its (main) axes and which ranges they show: the figures' layout, for
// the tests to find what should be drawn where. Fig. 9's are in cm; Fig. 10's whole side view
// in metres, along start -> goal and up.
Axes crossings_axes(const sim::Scenario& scenario, const std::vector<sim::TrialResult>& trials);
Axes replans_axes(const sim::Scenario& scenario, const sim::TrialResult& trial,
                  const sim::TrialRecording& recording);

// The sweep's axes: the clean rate's (0..100 %, and a margin) and the error's (0 to the largest,
// padded).
std::array<Axes, 2> sweep_axes(const tools::SweepSpec& spec,
                               const std::vector<tools::SweepRow>& rows);

// The figures' colour for each outcome, and its label ("clipped through").
Rgb outcome_colour(sim::Outcome outcome);
std::string outcome_label(sim::Outcome outcome);

}  // namespace hoop::plot
