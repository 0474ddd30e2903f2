// The gnuplot scripts of the forced response (IFORCE = 1): caseNN_forced.gp
// (response curves of every blade and the tuned rotor, from caseNN_forced.csv)
// and with NMC > 0 caseNN_amplification.gp (AF histogram with Whitehead's
// bound, from caseNN_amplification.csv). Called by study_plot_scripts.
#pragma once

#include "forced_study.hpp"

#include <map>
#include <string>

namespace mistflut {

std::map<std::string, std::string> forced_plot_scripts(const Case& c, const ForcedStudy& st);

}  // namespace mistflut
