#include "sailcone/cli/periodic_set.hpp"

#include "sailcone/output/periodic_output.hpp"
#include "sailcone/plot/periodic_plot.hpp"

namespace sailcone::cli {

void write_periodic_set(const OutputSet& set, const PeriodicAnalysis& r, const std::string& document_text,
                        const std::string& title) {
  if (!set.active()) return;
  write_json_and_csv(set.dir(), "periodic", document_text,
                     [&](std::ostream& csv) { output::write_periodic_csv(csv, r); });
  if (r.responses.empty()) {
    // Nothing to draw: the set is the document (which says what was lost) and its table.
    set.close({"periodic.json", "periodic.csv"});
    return;
  }
  plot::write_periodic_plots(r, title, set.dir());
  set.close();
}

}  // namespace sailcone::cli
