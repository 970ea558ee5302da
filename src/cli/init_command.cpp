// sailcone init KIND [--out FILE] [--force]: a template config that runs as it is.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/config/templates.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"

namespace sailcone::cli {

namespace {
struct InitArgs {
  std::string kind;
  std::string out_file;
};
}  // namespace

Command add_init_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<InitArgs>();
  std::string kinds;
  for (const std::string_view k : config::template_kinds) kinds += (kinds.empty() ? "" : ", ") + std::string(k);
  auto* sub =
      app.add_subcommand("init", "Write a template config that runs as it is (its description explains the keys)");
  sub->add_option("KIND", a->kind, "One of " + kinds)->required();
  sub->add_option("--out", a->out_file, "Write the template to FILE (default: print it)");
  sub->add_flag("--force", ctx.force, "Replace an existing --out FILE");
  Command c;
  c.app = sub;
  c.flags = {{"kind", "KIND"}, {"out", "--out"}, {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream&) {
    const std::string_view text = config::template_config(a->kind);
    if (a->out_file.empty()) {
      if (!ctx.validate_only) out << text;
      return exit_success;
    }
    const std::filesystem::path file(a->out_file);
    if (std::filesystem::exists(file) && !ctx.force) {
      throw input_error(fmt::format("--out: '{}' exists (use --force to replace it)", a->out_file));
    }
    if (ctx.validate_only) return exit_success;
    output::write_file_atomically(file, text);
    out << fmt::format("wrote {} ({} template); run it with: {}\n", a->out_file, a->kind,
                       config::template_command(a->kind));
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
