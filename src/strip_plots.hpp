// Pictures of the modal blade on strips (IBLADE = 3; strip_plots.cpp):
// caseNN_strip_modes (each mode's translation and twist along the span) and
// caseNN_participation (each eigenvalue's modal participation against its
// frequency). Empty unless IBLADE = 3.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"

#include <map>
#include <string>

namespace mistflut {

std::map<std::string, std::string> strip_plot_scripts(const Case& c, const CaseResult& r);

}  // namespace mistflut
