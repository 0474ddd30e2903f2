// Listing sections of the modal blade on strips (IBLADE = 3, docs/theory.md
// §8.2), used by listing_blade.cpp and listing.cpp: the strip and mode
// inputs, each eigenvalue's modal participation, and the mode shape per
// family. Each returns "" unless IBLADE = 3.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"

#include <string>

namespace mistflut {

// INPUT lines of IBLADE, NSTRIP, NMODE, and the STRIPS and BLADE MODES tables
// (strip cascades, widths, chords, densities; mode frequencies, generalised
// masses and shapes; GAMMAM, DPIM per blade and mode; FNDM with IMECH = 4).
std::string strip_model_echo(const Case& c);
std::string strip_tables(const Case& c);

// The eigenvalue table's participation columns "  MODE1  MODE2 ...": each
// family's share of sum |xi|^2.
std::string participation_heading(const Case& c);
std::string participation_columns(const Case& c, const FlutterMode& m);

// The mode-shape rows of mode m: per blade each family's amplitude and phase.
std::string modal_shape(const Case& c, const FlutterMode& m);

}  // namespace mistflut
