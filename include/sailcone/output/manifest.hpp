// sailcone — the manifest of an output set: DIR/manifest.json (schema sailcone.manifest) names
// every file a run wrote with its size and SHA-256, the command and the generator version.
// A run removes the old manifest before it writes anything and writes the new one last, so a
// directory with a manifest whose checksums match holds one whole run's files, and one
// without a manifest holds a run that did not finish.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sailcone::output {

inline constexpr const char* manifest_name = "manifest.json";

/// Removes DIR/manifest.json (before a run writes its first file); throws io_error if it cannot.
/// `replacing` (--force): the old manifest is kept aside as DIR/.manifest.previous.json, so that
/// write_manifest can remove what the previous set listed and this run did not write again.
void begin_output_set(const std::filesystem::path& dir, bool replacing = false);

/// Writes DIR/manifest.json for `files` (names in DIR, each must exist), atomically; first, with
/// a previous set kept aside, removes its files that `files` does not name (a set is never a
/// mix of two runs).
/// `hashed`: digests already taken of some of the files (name -> lower-case hex SHA-256; a
/// large file hashed while the figures were drawn); the others are hashed here, side by side.
void write_manifest(const std::filesystem::path& dir, const std::vector<std::string>& files,
                    const std::vector<std::string>& command, const std::map<std::string, std::string>& hashed = {});

}  // namespace sailcone::output
