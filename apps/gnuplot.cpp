#include "apps/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "apps/text_file.hpp"
#include "core/error.hpp"

namespace discern::apps {
namespace fs = std::filesystem;

std::string gnuplotQuote(const std::string& text) {
  std::string s = "'";
  for (char c : text) s += c == '\'' ? std::string("''") : std::string(1, c);
  return s + "'";
}

namespace {

std::string shellQuote(const std::string& text) {
  std::string s = "'";
  for (char c : text) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

bool gnuplotAvailable() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }

std::vector<std::string> renderFigure(const GnuplotFigure& f, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, 0, {}, "cannot create folder: " + ec.message());
  for (const auto& [name, content] : f.data) writeTextFile((fs::path(dir) / name).string(), content);
  const std::string gp = f.stem + ".gp";
  // The script draws with the terminal and output given on the command line (variables).
  writeTextFile((fs::path(dir) / gp).string(),
                "# " + f.stem + ": gnuplot -e \"term='pngcairo'; out='" + f.stem + ".png'\" " + gp + "\n" +
                    "if (!exists('term')) term = 'pngcairo'\nif (!exists('out')) out = '" + f.stem + ".png'\n" +
                    "set terminal term size " + std::to_string(f.width) + "," + std::to_string(f.height) +
                    "\nset termoption noenhanced\nset output out\n" + f.plot + "\nunset output\n");
  if (!gnuplotAvailable())
    throw GnuplotMissing("gnuplot is not installed (or not on PATH): the figures need it (Debian: apt-get "
                         "install gnuplot-nox); the data files and " + gp + " are written in " + dir);
  std::vector<std::string> written;
  for (const char* term : {"pngcairo", "svg"}) {
    const std::string ext = std::string(term) == "svg" ? ".svg" : ".png";
    // gnuplot writes the picture and its messages to files of unique names (text_file.hpp), so
    // that a file of the user's or a second run drawing into the same folder is never touched;
    // the command runs inside `dir`, so they are named relative to it.
    const fs::path tmp_path = reserveTemporaryFile(dir, f.stem, ext);
    const fs::path err_path = reserveTemporaryFile(dir, f.stem, ".gnuplot.err");
    const std::string tmp = tmp_path.filename().string(), err_name = err_path.filename().string();
    const std::string cmd = "cd " + shellQuote(dir) + " && gnuplot -e " +
                            shellQuote("term='" + std::string(term) + "'; out='" + tmp + "'") + " " +
                            shellQuote(gp) + " 2>" + shellQuote(err_name);
    const int rc = std::system(cmd.c_str());
    const std::string messages = readFile(err_path.string());
    fs::remove(err_path, ec);
    const fs::path final_path = fs::path(dir) / (f.stem + ext);
    if (rc != 0 || fs::file_size(tmp_path, ec) == 0) {
      fs::remove(tmp_path, ec);
      throw std::runtime_error("gnuplot failed on " + (fs::path(dir) / gp).string() + ": " + messages);
    }
    renameOnto(tmp_path.string(), final_path.string());
    written.push_back(final_path.string());
  }
  return written;
}

}  // namespace discern::apps
