#include "sailcone/plot/gnuplot.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gnuplot-iostream.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/internal/utf8.hpp"
#include "sailcone/output/io_error.hpp"

namespace sailcone::plot {

namespace {

/// gnuplot started by the program itself rather than by popen(3), so that its process id is
/// known: the signal handlers end it before they remove the temporaries it writes
/// (output::register_child_process), and its standard error goes to `err` without a shell.
class GnuplotProcess {
 public:
  explicit GnuplotProcess(const std::filesystem::path& err) {
    int fds[2];
    // Close-on-exec: gnuplots started at once by other threads must not hold this pipe open.
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      throw output::io_error(fmt::format("cannot start gnuplot: pipe: {}", std::strerror(errno)));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    // gnuplot starts with no signal blocked (the window below blocks them in this thread).
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
    char name[] = "gnuplot";
    char* argv[] = {name, nullptr};
    int rc = 0;
    {
      const output::ChildSpawnWindow window;  // a signal now waits until gnuplot is registered
      rc = ::posix_spawnp(&pid_, name, &actions, &attributes, argv, environ);
      if (rc == 0) slot_ = output::register_child_process(pid_);
    }
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (rc != 0) {
      ::close(fds[1]);
      throw output::io_error(fmt::format("cannot start gnuplot: {}", std::strerror(rc)));
    }
    pipe_ = ::fdopen(fds[1], "w");
    if (pipe_ == nullptr) {
      ::close(fds[1]);
      wait();
      throw output::io_error("cannot start gnuplot: fdopen failed");
    }
  }
  GnuplotProcess(const GnuplotProcess&) = delete;
  GnuplotProcess& operator=(const GnuplotProcess&) = delete;
  ~GnuplotProcess() { wait(); }

  /// The write end, for gnuplot-iostream, which closes it.
  FILE* release_pipe() { return std::exchange(pipe_, nullptr); }

  /// Closes the pipe if still held (gnuplot reads its end and exits) and reaps gnuplot.
  void wait() {
    if (pipe_ != nullptr) std::fclose(std::exchange(pipe_, nullptr));
    if (pid_ > 0) {
      while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
      }
      output::unregister_child_process(slot_);
      pid_ = -1;
    }
  }

 private:
  pid_t pid_ = -1;
  int slot_ = -1;
  FILE* pipe_ = nullptr;
};

}  // namespace

std::string gnuplot_quote(const std::filesystem::path& p) {
  std::string out = "'";
  for (char ch : p.string()) {
    if (ch == '\'')
      out += "''";  // gnuplot escapes a quote in '...' by doubling it
    else
      out += ch;
  }
  return out + "'";
}

std::string_view azimuthal_view_with_side_key() {
  return "set xlabel \"β cos φ [rad]   (φ = 0: toward +v)\" font ',11'\n"
         "set ylabel \"β sin φ [rad]   (φ = π/2: toward -r)\" font ',11'\n"
         "set key at screen 0.66,screen 0.86 left top Left reverse box lw 0.5 font ',10'\n"
         "set lmargin at screen 0.1\nset rmargin at screen 0.64\nset tmargin at screen 0.88\n"
         "set bmargin at screen 0.1\n";
}

std::string_view viridis_palette() {
  // matplotlib's viridis at 11 evenly spaced points (its published colour table).
  return "set palette defined (0 '#440154', 1 '#482475', 2 '#414487', 3 '#355F8D', 4 '#2A788E', 5 '#21918C', "
         "6 '#22A884', 7 '#44BF70', 8 '#7AD151', 9 '#BDDF26', 10 '#FDE725')\n";
}

std::string png_and_svg_passes(const std::string& cmd, const std::filesystem::path& png,
                               const std::filesystem::path& svg, int png_width, int png_height, int svg_width,
                               int svg_height) {
  // pngcairo draws a point of a given size at about 0.4 of what the SVG terminal draws (measured:
  // a ps 1.2 diamond is 9 px in a 1500 px PNG, 17 px in a 1200 px SVG). Scaled up so that a
  // marker takes the same fraction of the figure in both, as the lines and text already do; its
  // dashes, drawn about a third as long, are lengthened likewise.
  const double pointscale = 2.0 * static_cast<double>(png_width) / static_cast<double>(svg_width);
  return fmt::format(
      "set terminal pngcairo size {},{} enhanced font 'Sans,12' pointscale {:.3g} dashlength 2.5\nset output {}\n{}unset output\n"
      "set terminal svg size {},{} dynamic enhanced font 'Sans,12' background '#ffffff'\n"
      "set output {}\n{}unset output\n",
      png_width, png_height, pointscale, gnuplot_quote(png), cmd, svg_width, svg_height, gnuplot_quote(svg), cmd);
}

void run_gnuplot_two_outputs(
    const std::function<std::string(const std::filesystem::path&, const std::filesystem::path&)>& script,
    const std::filesystem::path& png, const std::filesystem::path& svg) {
  output::AtomicFile png_file(png);
  output::AtomicFile svg_file(svg);
  const output::AtomicFile err_file(png.parent_path() / "gnuplot-stderr.txt");
  // gnuplot reads a piped script a line at a time (as if typed), which is slow for large
  // data blocks; it loads the script from a temporary file instead (removed afterwards).
  output::AtomicFile script_file(png.parent_path() / "gnuplot-script.gp");
  script_file.stream() << script(png_file.temp_path(), svg_file.temp_path());
  script_file.stream().flush();
  if (!script_file.stream()) throw output::io_error(fmt::format("cannot write '{}'", script_file.temp_path().string()));
  {
    // gnuplot's complaints go to a temporary file so they can be reported, not lost.
    GnuplotProcess process(err_file.temp_path());
    {
      Gnuplot gp(process.release_pipe());
      gp << "load " << gnuplot_quote(script_file.temp_path()) << "\n" << std::flush;
    }  // the pipe is closed: gnuplot finishes the script and exits
    process.wait();
  }  // gnuplot has finished writing here
  for (const auto* f : {&png_file, &svg_file}) {
    // A full disk or a killed gnuplot leaves a file cut short: only a whole one is renamed.
    if (!plot_file_complete(f->temp_path())) {
      std::ifstream err(err_file.temp_path());
      // gnuplot echoes the offending line after a blank one: the first line with text is it.
      std::string first;
      while (first.empty() && std::getline(err, first)) {
      }
      throw output::io_error(
          fmt::format("gnuplot did not write '{}' whole{}", f->target().string(), first.empty() ? "" : ": " + first));
    }
  }
  png_file.commit();
  svg_file.commit();
}

void run_gnuplot_figures(const std::vector<Figure>& figures, const std::filesystem::path& dir) {
  std::vector<std::exception_ptr> errors(figures.size());
  internal::parallel_for(
      figures.size(), static_cast<unsigned>(figures.size()),
      [&](std::size_t i) {
        try {
          run_gnuplot_two_outputs(figures[i].script, dir / (figures[i].name + ".png"),
                                  dir / (figures[i].name + ".svg"));
        } catch (...) {
          errors[i] = std::current_exception();
        }
      },
      internal::Work::waits_on_processes);
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

std::string enhanced_safe_text(std::string s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    if (ch == '"') ch = '\'';
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == '\\') ch = ' ';
    // In a double-quoted string "\\_" reaches the enhanced-text parser as "\_": a literal '_'.
    if (std::string_view("_^{}@&~").find(ch) != std::string_view::npos) out += "\\\\";
    out += ch;
  }
  return out;
}

std::string titled(const std::string& head, const std::string& description, std::size_t width) {
  if (description.empty()) return enhanced_safe_text(head);
  // Each line in its own size group: enhanced text does not carry a group across "\n".
  std::string sub = wrapped_title(description, width, 2);
  std::string out;
  for (std::size_t at = 0;;) {
    const std::size_t nl = sub.find("\\n", at);
    out += "\\n{/*0.8 " + sub.substr(at, nl == std::string::npos ? std::string::npos : nl - at) + "}";
    if (nl == std::string::npos) break;
    at = nl + 2;
  }
  return enhanced_safe_text(head) + out;
}

std::string wrapped_title(const std::string& text, std::size_t width, std::size_t max_lines) {
  std::vector<std::string> words;
  {
    std::istringstream in(text);
    std::string w;
    while (in >> w) words.push_back(w);
  }
  std::vector<std::string> lines(1);
  std::size_t used = 0;  // words placed
  for (; used < words.size(); ++used) {
    const std::string& w = words[used];
    if (!lines.back().empty() && utf8_length(lines.back()) + 1 + utf8_length(w) > width) {
      if (lines.size() == max_lines) break;
      lines.emplace_back();
    }
    if (!lines.back().empty()) lines.back() += ' ';
    lines.back() += w;
  }
  if (used < words.size()) {
    // Cut at a word boundary outside any parenthesis, so that no "(0" is left dangling.
    std::string& last = lines.back();
    for (;;) {
      const auto open = std::count(last.begin(), last.end(), '(');
      const auto close = std::count(last.begin(), last.end(), ')');
      const bool fits = utf8_length(last) + 2 <= width;
      if (open <= close && fits) break;
      const std::size_t sp = last.rfind(' ');
      if (sp == std::string::npos) break;
      last.erase(sp);
    }
    while (!last.empty() && std::string_view(",;:-").find(last.back()) != std::string_view::npos) last.pop_back();
    last += " …";
  }
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i ? "\\n" : "") + enhanced_safe_text(lines[i]);
  return out;
}

std::string noenhanced_safe_text(std::string s) {
  for (char& ch : s) {
    if (ch == '"') ch = '\'';
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = ' ';
  }
  return s;
}

bool plot_file_complete(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 20) return false;
  std::string head(8, '\0');
  in.seekg(0);
  in.read(head.data(), 8);
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  if (!in) return false;
  if (head == std::string("\x89PNG\r\n\x1a\n", 8)) {
    // The IEND chunk (length 0, type, CRC) is a whole PNG's last 12 bytes.
    return end.substr(end.size() - 12) == std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  }
  // Anything else must be an SVG that ends with its closing tag (white space allowed after).
  const std::size_t last = end.find_last_not_of(" \t\r\n");
  return last != std::string::npos && last >= 5 && end.compare(last - 5, 6, "</svg>") == 0;
}

}  // namespace sailcone::plot
