#include "pipeline/analyse/Gnuplot.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sabo::analysis {

namespace fs = std::filesystem;

std::string gnuplotProblem() {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
        return "gnuplot is not installed (scripts/bootstrap installs gnuplot-nox)";
    if (std::system("echo 'set terminal pngcairo' | gnuplot > /dev/null 2>&1") != 0)
        return "gnuplot has no pngcairo terminal (install gnuplot-nox)";
    return "";
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string runGnuplot(const fs::path& dir, const std::string& name, const std::string& body, int width, int height) {
    const fs::path script = dir / (name + ".gp"), log = dir / (name + ".log");
    {
        std::ofstream f(script);
        f << fmt::format("# {}.png; rerun with: gnuplot {}.gp\n", name, name)
          << fmt::format("set terminal pngcairo size {},{} font \"DejaVu Sans,11\" noenhanced\n", width, height)
          << fmt::format("set output {}\n", quoted(name + ".png"))
          << "set datafile missing '?'\nset grid lc rgb '#dddddd'\nset key outside right top\n"
          << body << "\nunset output\n";
    }
    const std::string cmd = fmt::format("cd '{}' && gnuplot '{}' > '{}' 2>&1", dir.string(), script.filename().string(),
                                        log.filename().string());
    if (std::system(cmd.c_str()) == 0 && fs::is_regular_file(dir / (name + ".png"))) {
        std::error_code ec;
        fs::remove(log, ec);  // warnings of a figure that was drawn (e.g. an all-zero curve's empty range)
        return "";
    }
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    return fmt::format("gnuplot failed on {}: {}", script.string(), ss.str());
}

}  // namespace sabo::analysis
