#include "sailcone/internal/trade_journal.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/internal/record_seal.hpp"

namespace sailcone::output {

namespace {

namespace fs = std::filesystem;

struct Scan {
  std::string header;
  int version = record_seal_version;  ///< the header's format version (its records' seals)
  std::size_t records = 0;            ///< whole, verified records in sequence
  std::uintmax_t whole_bytes = 0;     ///< bytes up to the end of the last verified record
  std::size_t dropped = 0;            ///< lines after it (damaged, out of sequence, or torn)
  std::string drop_reason;            ///< why the first dropped line was refused
};

/// Why a record line (without its newline) cannot be kept as record number `expected`.
std::optional<std::string> record_error(const std::string& line, std::size_t expected, int version) {
  if (auto e = seal_error(line, version)) return e;
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::string("not a JSON object");
  const auto it = j.find("index");
  if (it == j.end() || !it->is_number_unsigned()) return std::string("no index");
  if (it->get<std::size_t>() != expected) {
    return fmt::format("index {} where {} was due", it->get<std::size_t>(), expected);
  }
  return std::nullopt;
}

/// Reads the header and keeps the records that are whole, sealed (their checksum matches)
/// and in index sequence, up to the first one that is not; a record is read one at a time,
/// so memory does not grow with the file.
Scan scan(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw io_error(fmt::format("cannot read '{}': {}", p.string(), std::strerror(errno)));
  Scan s;
  std::string line;
  bool first = true;
  bool stopped = false;
  while (std::getline(in, line)) {
    const bool torn = in.eof();  // no newline after it: cut by a kill
    if (first) {
      if (torn) break;
      s.header = line;
      {
        const nlohmann::json h = nlohmann::json::parse(line, nullptr, false);
        if (h.is_object() && h.contains("version") && h["version"].is_number_integer() &&
            h["version"].get<int>() == 1) {
          s.version = 1;
        }
      }
      first = false;
      s.whole_bytes += line.size() + 1;
      continue;
    }
    if (!stopped) {
      std::optional<std::string> why =
          torn ? std::optional<std::string>("cut short (no newline)") : record_error(line, s.records, s.version);
      if (!why) {
        ++s.records;
        s.whole_bytes += line.size() + 1;
        continue;
      }
      stopped = true;
      s.drop_reason = fmt::format("record {}: {}", s.records, *why);
    }
    ++s.dropped;
  }
  if (in.bad()) throw io_error(fmt::format("error reading '{}'", p.string()));
  return s;
}

void check_header(const fs::path& p, const Scan& s, const std::string& expected) {
  if (s.header != expected) {
    nlohmann::json h = nlohmann::json::parse(s.header, nullptr, false);
    const std::string got = h.is_object() && h.contains("config_hash") && h["config_hash"].is_string()
                                ? h["config_hash"].get<std::string>()
                                : std::string("none (not a sailcone trade file)");
    const nlohmann::json e = nlohmann::json::parse(expected);
    throw input_error(fmt::format(
        "resume: '{}' was written for another config or version (config hash {}, this config {}); rerun without "
        "`resume` and with `force` to start over",
        p.string(), got, e["config_hash"].get<std::string>()));
  }
}

/// Rewrites a version 1 journal as version 2: the header, and its first `records` records (all
/// verified) sealed again; atomically, so a kill leaves the old file or the new one.
void upgrade(const fs::path& p, const std::string& header, std::size_t records) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw io_error(fmt::format("cannot read '{}': {}", p.string(), std::strerror(errno)));
  AtomicFile out(p);
  out.stream() << header << '\n';
  std::string line;
  std::getline(in, line);  // the old header
  for (std::size_t i = 0; i < records && std::getline(in, line); ++i)
    out.stream() << seal_record(unsealed(line)) << '\n';
  out.commit();
}

}  // namespace

std::string TradeJournal::header_line(const std::string& config_hash, std::size_t points, int version) {
  nlohmann::ordered_json h;
  h["schema"] = "sailcone.trade.points";
  h["version"] = version;
  h["config_hash"] = config_hash;
  h["points"] = points;
  return h.dump();
}

TradeJournal::TradeJournal(const fs::path& dir, const std::string& config_hash, std::size_t points, bool resume,
                           bool force, const std::string& config_hash_v1)
    : partial_(dir / "points.jsonl.partial"), final_(dir / "points.jsonl") {
  const std::string header = header_line(config_hash, points);
  // A journal of version 1 of this same config is read (its own seals) and rewritten as 2.
  const auto same_config = [&](const fs::path& p, const Scan& s) {
    if (s.version == 1 && !config_hash_v1.empty() && s.header == header_line(config_hash_v1, points, 1)) {
      upgrade(p, header, s.records);
      return;
    }
    check_header(p, s, header);
  };
  std::error_code ec;
  if (resume) {
    if (fs::exists(partial_, ec)) {
      const Scan s = scan(partial_);
      if (s.header.empty()) {
        // Killed before the header was whole: nothing was recorded.
        fs::remove(partial_, ec);
      } else {
        same_config(partial_, s);
        done_ = s.records;
        if (done_ > points)
          throw input_error(
              fmt::format("resume: '{}' holds {} records, more than the {} points", partial_.string(), done_, points));
        dropped_ = s.dropped;
        drop_reason_ = s.drop_reason;
        // Keep only the verified records: everything after them is recomputed.
        fs::resize_file(partial_, s.whole_bytes, ec);
        if (ec) throw io_error(fmt::format("cannot truncate '{}': {}", partial_.string(), ec.message()));
      }
    } else if (fs::exists(final_, ec)) {
      const Scan s = scan(final_);
      if (s.dropped > 0 || s.records != points) check_header(final_, s, header);
      if (s.dropped > 0) {
        throw input_error(
            fmt::format("resume: '{}' is damaged ({}); rerun with `force`", final_.string(), s.drop_reason));
      }
      if (s.records != points) {
        throw input_error(
            fmt::format("resume: '{}' holds {} of {} points; rerun with `force`", final_.string(), s.records, points));
      }
      same_config(final_, s);
      done_ = points;
      complete_ = true;
      return;
    }
  } else if (!force) {
    for (const fs::path& p : {final_, partial_}) {
      if (fs::exists(p, ec)) {
        throw input_error(fmt::format("out: '{}' exists; pass `force` to replace it{}", p.string(),
                                      p == partial_ ? " or `resume` to continue it" : ""));
      }
    }
  }
  const bool fresh = done_ == 0 && !(resume && fs::exists(partial_, ec));
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (fresh ? O_TRUNC : 0), 0644);
  if (fd_ < 0) throw io_error(fmt::format("cannot open '{}' for writing: {}", partial_.string(), std::strerror(errno)));
  if (fresh) {
    running_.emplace();
    append(header + "\n");
  }
}

TradeJournal::~TradeJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void TradeJournal::append(const std::string& text) {
  if (complete_) return;
  std::string_view rest = text;
  while (!rest.empty()) {
    const ssize_t n = ::write(fd_, rest.data(), rest.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error(fmt::format("cannot write '{}': {}", partial_.string(), std::strerror(errno)));
    }
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  if (running_) running_->update(text);
  unflushed_bytes_ += text.size();
  // Every 8 MiB the kernel starts writing what is in the page cache, so that finish()'s fsync
  // has little left to wait for.
  if (unflushed_bytes_ >= writeback_step) {
    start_writeback(fd_);
    unflushed_bytes_ = 0;
  }
}

fs::path TradeJournal::finish() {
  if (complete_) return final_;
  if (::fsync(fd_) != 0) throw io_error(fmt::format("cannot sync '{}': {}", partial_.string(), std::strerror(errno)));
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::rename(partial_, final_, ec);
  if (ec)
    throw io_error(fmt::format("cannot rename '{}' to '{}': {}", partial_.string(), final_.string(), ec.message()));
  complete_ = true;
  if (running_) sha256_ = running_->hex();
  running_.reset();
  return final_;
}

}  // namespace sailcone::output
