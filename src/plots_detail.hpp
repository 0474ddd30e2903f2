// Internals shared by plots.cpp (case pictures) and study_plots.cpp (study
// pictures): the script preamble and the %{KEY} filling.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"

#include <map>
#include <string>

namespace mistflut {
namespace plots_detail {

extern const char* const preamble;  // set-up every script starts with

// v as "%.17g".
std::string number(double v);

// Replaces every %{KEY} of text by values[KEY]; a key without a value is a
// programming error (std::logic_error).
std::string fill(const std::string& text, const std::map<std::string, std::string>& values);

// The %{KEY} values every script of a case uses (PRE, NUMBER, TITLE, NBLADE).
std::map<std::string, std::string> case_values(const Case& c);

// The eigenvalue locus's ranges and placed nodal-diameter labels (XLO, XHI,
// YLO, YHI; E_LABELS, E_NLABELS, E_NOMITTED, E_OMITTED_TEXT), the tuned
// points (overlay) as obstacles.
void eigen_locus_labels(const Case& c, const CaseResult& r, bool overlay,
                        std::map<std::string, std::string>& v);

// The coefficient locus's (CXLO .. CYHI; C_LABELS ...), subresonant phases
// first.
void coeff_locus_labels(const Case& c, const CaseResult& r, std::map<std::string, std::string>& v);

// The loci scripts (plots_locus.cpp): Figs. 2, 3, 6, 13, 17, the eigenvalues p
// in the complex plane; Figs. 9, 10, 20, C_M(eta) over the N phases.
extern const char* const eigen_locus;
extern const char* const coeff_locus;

}  // namespace plots_detail
}  // namespace mistflut
