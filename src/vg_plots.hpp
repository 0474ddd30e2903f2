// The V-g / V-f picture of a sweep (mistflut --plot; docs/theory.md §8.1):
// damping Im p and frequency of the vg_modes least stable modes of every node
// (SweepPoint::modes) against the swept variable, two panels sharing the x
// axis, the zero-damping line and the flutter boundaries of
// caseNN_boundary.csv drawn as vertical lines with their values. A sweep of
// RFREQ with IPK = 1 is a sweep in flow speed and is drawn against
// U/U0 = RFREQ0/RFREQ (RFREQ0 the deck's). Points are joined into curves by
// following each mode from node to node (track_sweep_modes), not by rank, so
// crossing curves are not swapped. Files: sweep_modes.cpp (kept modes,
// tracking, caseNN_sweep_modes.csv), vg_plots.cpp (the script).
#pragma once

#include "deck.hpp"
#include "sweep.hpp"

#include <map>
#include <string>
#include <vector>

namespace mistflut {

// Thresholds of the tracking rule (track_sweep_modes).
constexpr double track_min_overlap = 0.9;  // |y_a^H y_b| / (|y_a| |y_b|) at least
constexpr double track_min_margin = 0.1;   // over the runner-up's overlap
constexpr double track_max_ratio = 0.5;    // nearest |dp| <= ratio * second nearest

// The curve (1-based, numbered in order of first appearance) of every kept
// mode: curve[i][j] for points[i].modes[j]. Mode a of node i and mode b of
// node i+1 are one curve when each is the other's best match and the match
// is unambiguous: with both shapes known, by eigenvector, the overlap
// o = |y_a^H y_b| / (|y_a| |y_b|) at least track_min_overlap and at least
// track_min_margin above every other candidate's of a and of b; without
// shapes, by eigenvalue, |p_a - p_b| at most track_max_ratio times the
// distance to the second nearest of either. A mode that matches nothing
// starts a new curve (drawn as a lone point when it has no continuation).
std::vector<std::vector<int>> track_sweep_modes(const std::vector<SweepPoint>& points);

// The curves drawn: those of track_sweep_modes that are among the vg_modes
// least stable at some node, renumbered 1.. in order of first appearance,
// each with all its kept modes (ranks up to vg_kept); 0 for the modes of
// the other curves. *ncurve: how many are drawn.
std::vector<std::vector<int>> drawn_curves(const std::vector<SweepPoint>& points, int* ncurve);

// caseNN_sweep_modes.csv: value,rank,p_re,p_im,freq_hz,logdec,nd,curve, one
// row per mode of a drawn curve (drawn_curves), grouped by curve and in sweep
// order within a curve; rank 1 is a node's least stable mode. Empty (no
// file) when the sweep kept no modes (NMC > 0).
std::string sweep_modes_table(const SweepResult& sw);

// The script caseNN_vg.gp ("caseNN_vg.gp" -> text), reading
// caseNN_sweep_modes.csv and caseNN_boundary.csv; none when the sweep kept no
// modes.
std::map<std::string, std::string> vg_plot_scripts(const Case& c, const SweepResult& sw);

}  // namespace mistflut
