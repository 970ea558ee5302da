// sailcone params: every derived quantity of the case with its unit.
#include <memory>

#include <CLI/CLI.hpp>

#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"

namespace sailcone::cli {

namespace {
struct ParamsArgs {
  std::string config;
  bool json = false;
};
}  // namespace

Command add_params_command(CLI::App& app) {
  auto a = std::make_shared<ParamsArgs>();
  auto* sub = app.add_subcommand("params", "Print every derived quantity with its unit");
  sub->add_option(
      "--config", a->config,
      "JSON config of the case (docs/reference/config.md#case-config); default: the embedded paper example");
  sub->add_flag("--json", a->json, "Print a sailcone.params JSON document");
  Command c;
  c.app = sub;
  c.flags = {{"config", "--config"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const Case k = load_config(a->config);
    warn_outside_closed_form_scope(k, err);
    if (ctx.validate_only) return exit_success;
    if (a->json)
      out << output::document_text(output::params_document(k), "params");
    else
      out << output::params_text(k);
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
