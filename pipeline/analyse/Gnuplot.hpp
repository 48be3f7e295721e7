#pragma once
// Figures through gnuplot (pngcairo terminal): a figure is a data file and a script
// written next to the PNG, so a user can restyle and rerun it (`gnuplot name.gp`).
#include <filesystem>
#include <string>

namespace sabo::analysis {

// Whether `gnuplot` is on PATH with the pngcairo terminal; otherwise the reason.
std::string gnuplotProblem();

// Writes dir/<name>.gp (the script body after a common preamble setting the pngcairo
// terminal, size and output dir/<name>.png) and runs it from `dir`. Returns "" on
// success, else gnuplot's complaint (its log is then kept in dir/<name>.log).
std::string runGnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& body,
                       int width = 1200, int height = 700);

// A gnuplot string literal (double quotes, escaped).
std::string quoted(const std::string& s);

}  // namespace sabo::analysis
