// libFuzzer target: the trade study's journal and its resume path (output/trade_journal,
// jobs/trade_study). The input is the content of DIR/points.jsonl.partial, as a run killed
// mid-way, a damaged disk or an editor may leave it, for a 6-point study of the paper's
// design. `trade_study` with resume must either refuse it (std::invalid_argument, naming the
// journal) or finish; a finished study's points.jsonl must hold the header and the records
// 0-5 in order, each either byte for byte the record of an uninterrupted run or a line of the
// input whose seal verifies (no record lost, doubled, reordered or kept damaged), and a
// refused one must not have put a points.jsonl in place. Anything else is a finding.
// (The seal detects damage, not forgery: libFuzzer's comparison tracing learns a record's
// checksum from the comparison itself and writes an edited record with a matching seal, which
// resume rightly keeps; the first finding of this target was exactly that.)
// Seeds: fuzz/corpus/journal (a complete journal, a cut one, one with a damaged record).
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/internal/record_seal.hpp"
#include "sailcone/jobs/trade_study.hpp"

namespace {

namespace fs = std::filesystem;

// The paper's sailcraft, Harris-Priester density, 3 altitudes x 2 c.m. offsets.
const char* const study_json = R"({
  "description": "journal fuzz study",
  "sailcraft": {"sail_area": 40.0, "sail_mass": 1.7, "bus_mass": 1.3, "cm_offset": 0.095,
                "drag_coefficient": 2.2, "specular_fraction": 0.45494383705809827},
  "orbit": {"altitude": 700000.0},
  "environment": {"atmosphere": "harris_priester_orbit_average"},
  "trade": {"sweep": {"altitude": {"from": 500000.0, "to": 1000000.0, "count": 3},
                      "cm_offset": {"from": 0.02, "to": 0.2, "count": 2},
                      "spin_ratio": -1.0, "target_beta_deg": 30.0},
            "target": "III.A.2"}
})";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Fixture {
  sailcone::config::TradeConfig config;
  fs::path root;
  std::string reference;  // points.jsonl of an uninterrupted run
  Fixture() : config(sailcone::config::parse_trade(nlohmann::json::parse(study_json), "journal fuzz study")) {
    root = fs::temp_directory_path() / ("sailcone-journal-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    sailcone::jobs::TradeStudyOptions o;
    o.out_dir = root / "reference";
    o.threads = 1;
    (void)sailcone::jobs::trade_study(config, o);
    reference = slurp(root / "reference" / "points.jsonl");
    // Seeds for the corpus, written beside the reference when asked.
    if (const char* seeds = std::getenv("SAILCONE_JOURNAL_SEEDS")) {
      const fs::path d(seeds);
      fs::create_directories(d);
      std::ofstream(d / "complete.jsonl", std::ios::binary) << reference;
      std::ofstream(d / "cut.jsonl", std::ios::binary) << reference.substr(0, reference.size() / 2);
      std::string damaged = reference;
      const auto at = damaged.find("\"tau_am\":");
      if (at != std::string::npos) damaged[at + 10] = damaged[at + 10] == '1' ? '2' : '1';
      std::ofstream(d / "damaged.jsonl", std::ios::binary) << damaged;
    }
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fx;
  const fs::path dir = fx.root / "resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "points.jsonl.partial", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  sailcone::jobs::TradeStudyOptions o;
  o.out_dir = dir;
  o.threads = 1;
  o.resume = true;
  try {
    const sailcone::jobs::TradeStudyResult r = sailcone::jobs::trade_study(fx.config, o);
    if (r.total != 6) std::abort();
    const std::vector<std::string> got = lines_of(slurp(dir / "points.jsonl"));
    const std::vector<std::string> want = lines_of(fx.reference);
    const std::vector<std::string> given = lines_of(std::string(reinterpret_cast<const char*>(data), size));
    const std::set<std::string> input(given.begin(), given.end());
    if (got.size() != want.size() || got.front() != want.front()) std::abort();  // lost or doubled records
    for (std::size_t i = 1; i < got.size(); ++i) {
      if (got[i] == want[i]) continue;
      // Not the computed record: only a sealed line taken from the journal may stand there.
      if (!input.count(got[i]) || sailcone::output::seal_error(got[i])) std::abort();
      if (nlohmann::json::parse(got[i]).at("index").get<std::size_t>() != i - 1) std::abort();  // misplaced
    }
  } catch (const std::invalid_argument&) {
    if (fs::exists(dir / "points.jsonl")) std::abort();  // an unverified journal renamed into place
  }
  return 0;
}
