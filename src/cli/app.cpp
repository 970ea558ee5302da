#include "sailcone/cli/app.hpp"

#include <exception>
#include <filesystem>

#include "sailcone/exceptions.hpp"

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/cli/command.hpp"
#include "sailcone/cli/option_types.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/version.hpp"

namespace sailcone::cli {

std::string translate_fields(std::string_view message, const FieldFlags& flags) {
  std::string s(message);
  // Fields quoted in the text: `field`.
  for (std::size_t open = s.find('`'); open != std::string::npos; open = s.find('`', open)) {
    const std::size_t close = s.find('`', open + 1);
    if (close == std::string::npos) break;
    const auto it = flags.find(std::string_view(s).substr(open + 1, close - open - 1));
    if (it == flags.end()) {
      open = close + 1;
      continue;
    }
    s.replace(open, close - open + 1, it->second);
    open += it->second.size();
  }
  // The field a message starts with: "field: ...".
  const std::size_t colon = s.find(": ");
  if (colon != std::string::npos) {
    const auto it = flags.find(std::string_view(s).substr(0, colon));
    if (it != flags.end()) s.replace(0, colon, it->second);
  }
  return s;
}

namespace {

/// Forwards to a stream buffer and remembers the errno of the first write or flush that fails.
class CheckedOutput : public std::streambuf {
 public:
  explicit CheckedOutput(std::streambuf* to) : to_(to) {}
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] int cause() const { return cause_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    errno = 0;
    if (failed_ || traits_type::eq_int_type(to_->sputc(traits_type::to_char_type(c)), traits_type::eof())) {
      fail();
      return traits_type::eof();
    }
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    errno = 0;
    const std::streamsize put = failed_ ? 0 : to_->sputn(s, n);
    if (put < n) fail();
    return put;
  }
  int sync() override {
    errno = 0;
    if (failed_ || to_->pubsync() != 0) {
      fail();
      return -1;
    }
    return 0;
  }

 private:
  void fail() {
    if (!failed_) cause_ = errno;
    failed_ = true;
  }
  std::streambuf* to_;
  bool failed_ = false;
  int cause_ = 0;
};

}  // namespace

int exit_status_for(const std::exception_ptr& error, const FieldFlags& flags, std::ostream& err) {
  try {
    std::rethrow_exception(error);
  } catch (const input_error& e) {
    err << "sailcone: error: " << translate_fields(e.what(), flags) << '\n';
    return exit_bad_input;
  } catch (const io_error& e) {
    err << "sailcone: I/O error: " << e.what() << '\n';
    return exit_io_failure;
  } catch (const std::filesystem::filesystem_error& e) {
    err << "sailcone: I/O error: " << e.what() << '\n';
    return exit_io_failure;
  } catch (const analysis_error& e) {
    err << "sailcone: analysis failure: " << e.what() << '\n';
    return exit_analysis_failure;
  } catch (const std::exception& e) {
    err << "sailcone: internal error (please report it with the command and config): " << e.what() << '\n';
    return exit_analysis_failure;
  } catch (...) {
    err << "sailcone: internal error (please report it with the command and config): unknown exception\n";
    return exit_analysis_failure;
  }
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool validate_only) {
  RunContext ctx;
  ctx.validate_only = validate_only;
  ctx.command.push_back("sailcone");
  ctx.command.insert(ctx.command.end(), args.begin(), args.end());
  CLI::App app{
      "sailcone: equilibria, stability and bifurcations of spinning solar sails in "
      "circular orbits (Lawrence & Whorton). Exit status: 0 success, 1 analysis "
      "failure, 2 bad input or usage, 3 I/O failure.",
      "sailcone"};
  app.set_version_flag("--version", std::string(version()));
  app.require_subcommand(1);
  const std::vector<Command> commands{
      add_params_command(app),           add_equilibria_command(app, ctx), add_bifurcation_command(app, ctx),
      add_verify_command(app),           add_min_gain_command(app, ctx),   add_simulate_command(app, ctx),
      add_trade_command(app, ctx),       add_periodic_command(app, ctx),   add_continue_command(app, ctx),
      add_min_damping_command(app, ctx), add_init_command(app, ctx),       add_report_command(app, ctx),
      add_season_command(app, ctx),      add_linearize_command(app, ctx),  add_root_locus_command(app, ctx)};
  name_option_values(app);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ExtrasError& e) {
    // CLI11 takes the arguments reversed, so it lists the unexpected ones backwards: put them
    // back in the order they were given.
    std::string text = e.what();
    const std::string lead = "not expected: ";
    if (const auto at = text.find(lead); at != std::string::npos) {
      std::istringstream words(text.substr(at + lead.size()));
      std::vector<std::string> extras{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
      std::reverse(extras.begin(), extras.end());
      text.resize(at + lead.size());
      for (std::size_t i = 0; i < extras.size(); ++i) text += (i ? " " : "") + extras[i];
    }
    err << "sailcone: error: " << text << "\nRun with --help for more information.\n";
    return exit_bad_input;
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that succeed: CLI11 prints them. Every other one in the
    // form of every other error of the tool.
    if (e.get_exit_code() == 0) return app.exit(e, out, err) == 0 ? exit_success : exit_bad_input;
    err << "sailcone: error: " << e.what() << "\nRun with --help for more information.\n";
    return exit_bad_input;
  }
  for (const Command& c : commands) {
    if (!*c.app) continue;
    // A flag given an empty value ('--from ""', '--out ""') is a typo or a shell variable that
    // was not set, never "not given": refuse it, naming the flag.
    for (const CLI::Option* o : c.app->get_options()) {
      if (o->count() == 0 || o->get_expected_min() == 0) continue;
      for (const std::string& v : o->results()) {
        if (v.find_first_not_of(" \t") == std::string::npos) {
          err << "sailcone: error: " << (o->get_name().empty() ? o->get_name(true, true) : o->get_name())
              << ": must not be empty, got \"" << v << "\"\n";
          return exit_bad_input;
        }
      }
    }
    try {
      // What goes to standard output must arrive: a full disk or a closed pipe behind it is an
      // I/O failure (exit 3) with its cause, not a success. The first failed write's errno is
      // kept (the stream only says that something failed, and later writes are no-ops).
      CheckedOutput checked(out.rdbuf());
      std::ostream checked_out(&checked);
      // What a signal leaves (said by the handler, internal/atomic_file): whole files only, no
      // manifest; a trade's journal, from which --resume goes on.
      const std::string name = c.app->get_name();
      output::set_interrupt_note(
          name == "trade" || name == "report"
              ? fmt::format("the temporaries are removed and no manifest is written; the journal "
                            "(points.jsonl.partial{}) is kept: rerun the same command with --resume to go on",
                            name == "report" ? ", under trade/" : "")
              : fmt::format("`sailcone {}` stopped; the temporaries are removed, the files already whole are kept, "
                            "and no manifest is written (the set is not whole)",
                            name));
      const int status = c.run(ctx, checked_out, err);
      checked_out.flush();
      if (checked.failed()) {
        err << "sailcone: I/O error: cannot write to standard output: "
            << (checked.cause() != 0 ? std::strerror(checked.cause()) : "the write failed") << '\n';
        return exit_io_failure;
      }
      return status;
    } catch (...) {
      return exit_status_for(std::current_exception(), c.flags, err);
    }
  }
  return exit_bad_input;
}

}  // namespace sailcone::cli
