// sailcone periodic's output set: the document and its table, then the figures when there is a
// response to draw. With none (an analysis result, exit status 1: every start lost) the set is
// the document, which says what was lost and where, and its table, with their manifest: gnuplot
// is not asked to draw an empty response (issue 32 item 15: it failed, and the set was left
// without a manifest under an I/O error).
#pragma once

#include <string>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/cli/output_set.hpp"

namespace sailcone::cli {

/// Writes the set into the opened `set`'s directory and closes it (writes its manifest).
void write_periodic_set(const OutputSet& set, const PeriodicAnalysis& r, const std::string& document_text,
                        const std::string& title);

}  // namespace sailcone::cli
