// pipeline: the sabo command line.
//   pipeline build-terrain --case data/yohutagawa/case.toml --out runs/yohutagawa
// Each subcommand is one stage; see README.md.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"sabo: debris-flow pipeline (build-terrain, simulate, analyse)"};
    app.require_subcommand(1);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
