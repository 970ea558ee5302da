#include "sailcone/jobs/trade_study.hpp"

#include <chrono>
#include <cstdint>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/internal/sha256.hpp"
#include "sailcone/internal/trade_journal.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/manifest.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/output/trade_points_csv.hpp"
#include "sailcone/trade/mpi_transport.hpp"
#include "sailcone/trade/trade_runner.hpp"

namespace sailcone::jobs {

const std::vector<const char*>& trade_output_names() {
  static const std::vector<const char*> names{"summary.json",
                                              "points.csv",
                                              "stability_map.png",
                                              "stability_map.svg",
                                              "km_per_day_map.png",
                                              "km_per_day_map.svg",
                                              "k_min_map.png",
                                              "k_min_map.svg",
                                              "target_km_per_day_map.png",
                                              "target_km_per_day_map.svg",
                                              "season_stable_map.png",
                                              "season_stable_map.svg",
                                              "season_raise_rate_map.png",
                                              "season_raise_rate_map.svg",
                                              "torque_ratios.png",
                                              "torque_ratios.svg"};
  return names;
}

void TradeStudyOptions::validate() const {
  if (threads > 1024) throw input_error(fmt::format("threads: must be an integer in [1, 1024], got '{}'", threads));
  if (resume && force) throw input_error("resume: cannot be combined with `force` (which starts over)");
}

TradeSummaryParts summarize_trade(const config::TradeConfig& tc, const std::vector<trade::PointDigest>& digests) {
  const auto [lo, hi] = trade::default_profile_range(tc.spec.base);
  TradeSummaryParts p{trade::torque_profile(tc.spec.base, lo, hi, trade_profile_samples), {}};
  p.summary = trade::summarize(tc.spec, digests, tc.map_axes);
  return p;
}

TradeStudyResult trade_study(const config::TradeConfig& tc, const TradeStudyOptions& options) {
  options.validate();
  const std::filesystem::path& dir = options.out_dir;
  std::unique_ptr<trade::MpiSession> mpi = trade::mpi_session_if_launched();
  TradeStudyResult r;
  r.root = !mpi || mpi->rank() == 0;
  r.ranks = mpi ? static_cast<unsigned>(mpi->ranks()) : 1u;
  r.total = trade::point_count(tc.spec);
  // The root prepares the output; every rank learns whether it could, and where to start.
  std::shared_ptr<output::DirectoryLock> lock;  // the root's; handed to the result for the maps
  std::optional<output::TradeJournal> journal;
  std::exception_ptr setup_error;
  if (r.root) {
    try {
      if (!options.resume) {
        output::refuse_existing_outputs(dir, trade_output_names(), options.force, "`resume` to continue the study");
      }
      lock = std::make_shared<output::DirectoryLock>(output::prepare_output_directory(dir, "out"));
      if (!options.resume) {
        output::refuse_existing_outputs(dir, trade_output_names(), options.force, "`resume` to continue the study");
      }
      output::begin_output_set(dir, options.force);  // no manifest while the set is being written
      journal.emplace(dir, tc.config_hash, r.total, options.resume, options.force, tc.config_hash_v1);
    } catch (...) {
      setup_error = std::current_exception();
    }
  }
  std::size_t first = journal ? journal->done() : 0;
  if (mpi) {
    const std::size_t code = mpi->broadcast(setup_error ? r.total + 1 : first);
    if (code > r.total) {
      if (setup_error) std::rethrow_exception(setup_error);
      // The root's setup failed and it says why; the other ranks stop with it, silently.
      r.setup_failed_on_root = true;
      return r;
    }
    first = code;
  } else if (setup_error) {
    std::rethrow_exception(setup_error);
  }
  r.resumed_from = first;
  r.directory_lock = lock;
  if (r.root && journal && journal->dropped() > 0 && options.on_dropped) {
    options.on_dropped(journal->dropped(), journal->drop_reason());
  }
  if (r.root && options.on_start) options.on_start(first, r.total);
  const auto start = std::chrono::steady_clock::now();
  trade::RunOptions run;
  run.threads = options.threads;
  run.chunk_points = trade::chunk_points_for(tc.spec);
  run.first_index = first;
  // Points computed here are digested as they are formatted (each index by one worker);
  // points from another rank arrive as text and are digested from it.
  std::vector<trade::PointDigest> digests(r.root ? r.total : 0);
  std::vector<unsigned char> digested(r.root ? r.total : 0, 0);
  const bool root = r.root;
  const bool with_season = tc.spec.season.has_value(), with_robust = tc.spec.robust.has_value();
  // A study from its first point writes points.csv as it goes: each row is made from its record
  // by the worker that formatted it (the parse of the record, the costly part, in parallel) and
  // written in order by the sink, the same bytes as rows made from the finished file. A resumed
  // study makes the whole table from the file at the end.
  std::optional<output::AtomicFile> streamed_csv;
  std::optional<output::Sha256> csv_hash;  // of the streamed table's bytes, for the manifest
  std::uintmax_t csv_unflushed = 0;        // [B] written since the table's last writeback
  std::vector<std::string> rows;
  if (root && first == 0) {
    streamed_csv.emplace(dir / "points.csv");
    const std::string header = output::points_csv_header(with_season, with_robust);
    streamed_csv->stream() << header;
    csv_hash.emplace();
    csv_hash->update(header);
    rows.resize(r.total);
  }
  const bool stream_rows = streamed_csv.has_value();
  const trade::Formatter format = [&](const trade::DesignPointResult& p) {
    std::string record = output::trade_record(p);
    if (root) {
      digests[p.point.index] = trade::digest_of(p);
      digested[p.point.index] = 1;
      if (stream_rows) rows[p.point.index] = output::points_csv_row_of_line(record, with_season, with_robust);
    }
    return record;
  };
  const trade::Sink sink = [&](std::size_t lo, std::size_t hi, const std::string& text) {
    journal->append(text);
    std::size_t pos = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t end = text.find('\n', pos);
      if (!digested[i]) digests[i] = output::digest_of_line(text.substr(pos, end - pos));
      if (stream_rows) {
        // Another rank's point arrives as text: its row is made here.
        if (rows[i].empty())
          rows[i] =
              output::points_csv_row_of_line(std::string_view(text).substr(pos, end - pos), with_season, with_robust);
        streamed_csv->stream() << rows[i];
        csv_hash->update(rows[i]);
        csv_unflushed += rows[i].size();
        std::string().swap(rows[i]);  // written: its memory goes back
      }
      pos = end + 1;
    }
    if (csv_unflushed >= output::writeback_step) {
      // As the journal does: the table is mostly on disk when it is committed.
      streamed_csv->start_writeback();
      csv_unflushed = 0;
    }
  };
  try {
    r.evaluated = trade::run_trade(tc.spec, run, format, sink, mpi.get(),
                                   root ? options.progress : std::function<void(std::size_t, std::size_t)>{});
  } catch (...) {
    if (mpi && mpi->ranks() > 1) {
      // One rank failing must not leave the others waiting for its chunks.
      try {
        throw;
      } catch (const std::exception& e) {
        if (options.error_stream) *options.error_stream << "sailcone: rank " << mpi->rank() << ": " << e.what() << '\n';
      }
      mpi->abort(options.mpi_abort_status);
    }
    throw;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!root) return r;
  // The two large files are whole now. A fresh study's are synced and renamed while the summary
  // is made and the caller draws the maps (on_summary): their fsync (0.11 s for the 206 MB of a
  // 10^5-point study) only waits for the disk, and their digests were taken as they were written.
  // A resumed study reads its records back for the table and the earlier digests, so it finishes
  // them first, and hashes the two files while the maps are drawn.
  std::future<void> durable;
  if (streamed_csv) {
    durable = std::async(std::launch::async, [&] {
      r.records = journal->finish();
      streamed_csv->commit();
      // A resume whose journal held only its header starts from point 0 but did not write it.
      r.records_sha256 = journal->sha256() ? *journal->sha256() : output::sha256_file_hex(r.records);
      r.table_sha256 = csv_hash->hex();
    });
  } else {
    r.records = journal->finish();
    // The flat table, from the finished record file: the same bytes however the study ran.
    output::AtomicFile csv(dir / "points.csv");
    output::write_points_csv(r.records, csv.stream(), with_season, with_robust);
    csv.commit();
    durable = std::async(std::launch::async, [&] {
      r.records_sha256 = output::sha256_file_hex(r.records);
      r.table_sha256 = output::sha256_file_hex(dir / "points.csv");
    });
  }
  if (first > 0) {
    std::vector<trade::PointDigest> earlier = output::digests_from_file(r.records, first, options.threads);
    std::move(earlier.begin(), earlier.end(), digests.begin());
  }
  TradeSummaryParts parts = summarize_trade(tc, digests);
  r.profile = std::move(parts.profile);
  r.summary = std::move(parts.summary);
  // summary.json after the maps: its fsync would wait for the large files' (ext4 commits in order).
  if (options.on_summary) options.on_summary(*r.summary, *r.profile);
  output::write_file_atomically(
      dir / "summary.json",
      output::document_text(output::trade_summary_document(tc, *r.summary, *r.profile), "summary.json"));
  durable.get();
  return r;
}

}  // namespace sailcone::jobs
