// The case file's arrays of tables ([[fluid]] and friends): per-element defaults and
// required keys, element-indexed keys in messages and --set, and the rule that a
// required key is required only when its table is present.
#include "TestSupport.hpp"
#include "pipeline/case/CaseFile.hpp"
#include "pipeline/schema/CaseSchema.hpp"
#include "core/Error.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sabo;

namespace {
// Writes `body` as the scratch folder's case.toml and loads it.
CaseFile loadText(const test::ScratchDir& dir, const std::string& body, const std::vector<std::string>& sets = {}) {
    std::ofstream(dir / "case.toml") << body;
    return CaseFile::load(dir / "case.toml", caseParameters(), sets);
}
const char* kTwoFluids = R"(
[simulate]
particle_spacing = 0.01
end_time = 1.0
[[material]]
name = "water"
[[fluid]]
material = "water"
min = [0, 0, 0]
max = [1, 0, 1]
[[fluid]]
material = "water"
min = [2, 0, 0]
max = [3, 0, 1]
velocity = [1, 0, 0]
)";
}  // namespace

TEST_CASE("Case file: arrays of tables", "[case][simulate]") {
    test::ScratchDir dir("case-arrays");
    const auto cf = loadText(dir, kTwoFluids);
    CHECK(cf.count("fluid") == 2);
    CHECK(cf.count("material") == 1);
    CHECK(cf.count("rigid") == 0);
    CHECK(cf.string("fluid[1].material") == "water");
    CHECK(cf.numbers("fluid[1].velocity") == std::vector<double>{1, 0, 0});
    CHECK(cf.numbers("fluid[0].velocity") == std::vector<double>{0, 0, 0});  // default per element
    CHECK(cf.boolean("fluid[0].hydrostatic"));
    CHECK(cf.string("material[0].model") == "newtonian");
    CHECK(cf.has("fluid[1].velocity"));
    CHECK_FALSE(cf.has("fluid[0].velocity"));
    CHECK(cf.hasTable("simulate"));
    CHECK_FALSE(cf.hasTable("terrain"));  // terrain.points is required only with [terrain]
    CHECK_THROWS_WITH(cf.requireTable("terrain", "build-terrain needs it"),
                      Catch::Contains("no [terrain] table") && Catch::Contains("build-terrain needs it"));

    const auto set = loadText(dir, kTwoFluids, {"fluid[1].material=mud"});
    CHECK(set.string("fluid[1].material") == "mud");
    CHECK_THROWS_WITH(loadText(dir, kTwoFluids, {"fluid[5].material=mud"}),
                      Catch::Contains("no [[fluid]] element '5' (2 elements; index 2 adds one)"));
    // One past the last element adds one, in the order the overrides come.
    const auto added = loadText(dir, kTwoFluids, {"fluid[2].material=mud", "fluid[2].min=[4, 0, 0]", "fluid[2].max=[5, 0, 1]"});
    CHECK(added.count("fluid") == 3);
    CHECK(added.string("fluid[2].material") == "mud");
    CHECK(added.numbers("fluid[2].velocity") == std::vector<double>{0, 0, 0});
    CHECK(loadText(dir, kTwoFluids, {"rigid[0].name=tank", "rigid[0].type=open_tank"}).count("rigid") == 1);
}

TEST_CASE("Case file: errors inside arrays of tables name the element", "[case][simulate]") {
    test::ScratchDir dir("case-arrays-bad");
    auto load = [&](const std::string& body) { loadText(dir, body); };
    CHECK_THROWS_WITH(load(std::string(kTwoFluids) + "matrial = \"x\"\n"),
                      Catch::Contains("unknown key 'fluid[1].matrial'") &&
                          Catch::Contains("did you mean 'fluid[].material'"));
    CHECK_THROWS_WITH(load(std::string(kTwoFluids) + "hydrostatic = 3\n"),
                      Catch::Contains("fluid[1].hydrostatic = 3") && Catch::Contains("expected true or false"));
    CHECK_THROWS_WITH(load(std::string(kTwoFluids) + "[[fluid]]\nmaterial = \"water\"\n"),
                      Catch::Contains("required key 'fluid[2].max' is missing"));
    CHECK_THROWS_WITH(load(std::string(kTwoFluids) + "[[material]]\nmodel = \"kelvin\"\nname = \"k\"\n"),
                      Catch::Contains("material[1].model = \"kelvin\"") && Catch::Contains("newtonian, bingham, meph"));
    CHECK_THROWS_WITH(load("fluid = [1, 2]\n"), Catch::Contains("fluid: expected an array of tables"));
}
