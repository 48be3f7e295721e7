// Parameter declarations (ParamGroup): a key declared once gives the schema row (type,
// unit, default from the struct, range), the read into its member, the rule checks and
// the fingerprint; the case's whole schema declares every key once.
#include "TestSupport.hpp"
#include "pipeline/schema/CaseSchema.hpp"
#include "pipeline/case/ParamGroup.hpp"
#include "pipeline/simulate/SimulateParameters.hpp"
#include "core/Error.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>

using namespace sabo;

namespace {

enum class Shape { Round, Square };

struct Inner {
    double depth = 0.5;
};

struct Thing {
    std::string name = "thing";
    double size = 1.0;
    int count = 3;
    bool on = true;
    Shape shape = Shape::Square;
    std::optional<double> limit;
    std::vector<std::string> tags;
    Inner inner;
    double derived = 0;
    int steps = 10;
};

struct Vec {  // a 3-vector as vector3 wants it
    double v[3] = {0, 0, 0};
    Vec() = default;
    Vec(double x, double y, double z) : v{x, y, z} {}
    double operator[](int i) const { return v[i]; }
};

struct Item {
    std::string name;
    double weight = 1;
    Vec where;
};

ParamGroup<Thing> thingGroup() {
    return declare<Thing>("thing", [](ParamGroup<Thing>& g) {
        g.text("name", &Thing::name, {.doc = "Name."});
        const Key size = g.number("size", &Thing::size,
                                  {.unit = "m", .min = 0, .max = 10, .minExclusive = true, .doc = "Size."});
        g.integer("count", &Thing::count, {.min = 1, .max = 9, .doc = "Count."});
        g.boolean("on", &Thing::on, {.doc = "Switch."});
        g.choice("shape", &Thing::shape, {{"round", Shape::Round}, {"square", Shape::Square}}, {.doc = "Shape."});
        g.number("limit", &Thing::limit, {.unit = "m", .min = 0, .doc = "Optional limit."});
        g.strings("tags", &Thing::tags, {.doc = "Tags."});
        const Key depth = g.number("inner.depth", in(&Thing::inner, &Inner::depth), {.unit = "m", .doc = "Nested."});
        const Key derived = g.number("derived", &Thing::derived, {.defaultText = "2 x size", .doc = "Computed default."});
        g.integer("steps", &Thing::steps, {.min = 1, .max = 100, .runControl = true, .doc = "Run control."});
        g.rule([=](const Check& c, Thing& t) {
            if (!c.has(derived)) t.derived = 2 * t.size;
            if (t.inner.depth > t.size) c.fail(depth, "must not exceed " + c.name(size));
        });
    });
}

}  // namespace

TEST_CASE("ParamGroup: the schema row comes from the declaration and the struct's defaults", "[case][params]") {
    const auto g = thingGroup();
    std::map<std::string, ParamSpec> rows;
    for (const auto& s : g.specs()) rows[s.key] = s;
    CHECK(rows.at("thing.size").defaultString() == "1");
    CHECK(rows.at("thing.size").rangeText() == "(0, 10]");
    CHECK(rows.at("thing.size").unit == "m");
    CHECK(rows.at("thing.count").type == ParamType::Integer);
    CHECK(rows.at("thing.count").defaultString() == "3");
    CHECK(rows.at("thing.shape").defaultString() == "\"square\"");
    CHECK(rows.at("thing.shape").rangeText() == "one of: round, square");
    CHECK(rows.at("thing.limit").defaultString() == "none");
    CHECK(rows.at("thing.tags").defaultString() == "[]");
    CHECK(rows.at("thing.inner.depth").defaultString() == "0.5");
    CHECK(rows.at("thing.derived").defaultString() == "2 x size");
    CHECK(g.key(&Thing::size).name() == "thing.size");
    CHECK(g.key(in(&Thing::inner, &Inner::depth)).name() == "thing.inner.depth");
    CHECK(g.runControlKeys() == std::vector<std::string>{"thing.steps"});
    CHECK_THROWS_AS(declare<Thing>("thing",
                                   [](ParamGroup<Thing>& d) {
                                       d.number("size", &Thing::size, {.doc = "a"});
                                       d.number("size", &Thing::derived, {.doc = "b"});
                                   }),
                    std::logic_error);
}

TEST_CASE("ParamGroup: read fills the members, rules compute defaults and fail naming the key", "[case][params]") {
    test::ScratchDir dir("param-group");
    const auto g = thingGroup();
    auto load = [&](const std::string& body) {
        std::ofstream(dir / "case.toml") << body;
        return CaseFile::load(dir / "case.toml", g.specs());
    };
    const Thing t = g.from(load("[thing]\nsize = 2\nshape = \"round\"\ninner.depth = 1.5\nlimit = 4\ntags = [\"a\"]\n"));
    CHECK(t.size == 2);
    CHECK(t.count == 3);  // the default
    CHECK(t.shape == Shape::Round);
    CHECK(t.inner.depth == 1.5);
    CHECK(t.limit == 4.0);
    CHECK(t.tags == std::vector<std::string>{"a"});
    CHECK(t.derived == 4.0);  // the rule's computed default
    CHECK_FALSE(g.from(load("[thing]\n")).limit);

    const std::string file = (dir / "case.toml").string();
    CHECK_THROWS_WITH(g.from(load("[thing]\nsize = 1\n[thing.inner]\ndepth = 3\n")),
                      file + ": thing.inner.depth = 3: must not exceed thing.size");
    CHECK_THROWS_WITH(load("[thing]\nsize = 0\n"), Catch::Contains("thing.size = 0") && Catch::Contains("(0, 10]"));

    // The fingerprint: every key but run control, at full precision; the changes name the key.
    Thing a = t, b = t;
    b.size = 0.1;
    b.steps = 99;
    const std::string fa = g.fingerprint(a), fb = g.fingerprint(b);
    CHECK_THAT(fb, Catch::Contains("thing.size=0.10000000000000001\n"));
    CHECK_THAT(fa, !Catch::Contains("thing.steps"));
    CHECK(fingerprintChanges(fa, fb) == std::vector<std::string>{"thing.size: 2 in the checkpoint, 0.1 now"});
    CHECK(fingerprintChanges(fa, fa).empty());
    CHECK_THAT(fingerprintChanges("dim=3 L0=0.1", fa).front(), Catch::Contains("earlier version"));
}

TEST_CASE("ParamGroup: arrays of tables, one struct per element, unique and shared values", "[case][params]") {
    test::ScratchDir dir("param-group-array");
    const auto g = declare<Item>("item[]", [](ParamGroup<Item>& d) {
        const Key name = d.text("name", &Item::name, {.required = true, .doc = "Name."});
        const Key weight = d.number("weight", &Item::weight, {.unit = "kg", .min = 0, .doc = "Weight."});
        d.vector3("where", &Item::where, {.unit = "m", .doc = "Position."});
        d.unique(name, "an item of that name exists already");
        d.same(weight, "every item weighs the same");
    });
    auto load = [&](const std::string& body) {
        std::ofstream(dir / "case.toml") << body;
        return CaseFile::load(dir / "case.toml", g.specs());
    };
    const auto items = g.readAll(load("[[item]]\nname = \"a\"\nwhere = [1, 2, 3]\n[[item]]\nname = \"b\"\n"));
    REQUIRE(items.size() == 2);
    CHECK(items[0].where[2] == 3.0);
    CHECK(items[1].where[2] == 0.0);
    CHECK(g.fingerprint(items[1], 1) == "item[1].name=b\nitem[1].weight=1\nitem[1].where=0,0,0\n");
    CHECK_THROWS_WITH(g.readAll(load("[[item]]\nname = \"a\"\n[[item]]\nname = \"a\"\n")),
                      Catch::Contains("item[1].name = \"a\": an item of that name exists already"));
    CHECK_THROWS_WITH(g.readAll(load("[[item]]\nname = \"a\"\n[[item]]\nname = \"b\"\nweight = 2\n")),
                      Catch::Contains("item[1].weight = 2: every item weighs the same (item[0].weight = 1)"));
}

TEST_CASE("The case schema declares every key once, and the particle spacing has one key", "[case][params]") {
    std::set<std::string> seen;
    for (const auto& p : caseParameters()) {
        INFO(p.key);
        CHECK(seen.insert(p.key).second);
    }
    CHECK(seen.count("simulate.particle_spacing"));
    CHECK_FALSE(seen.count("seeding.particle_spacing"));
    // The yield stress: declared with the material, bound to MaterialParams::yield_stress.
    CHECK(materialParameters().key(&solver::MaterialParams::yield_stress).name() == "material[].yield_stress");
}

TEST_CASE("Grain materials: the run-wide contact controls are compared as read", "[case][params][grains]") {
    test::ScratchDir dir("param-group-grains");
    auto load = [&](const std::string& second) {
        std::ofstream(dir / "case.toml") << "[[grain_material]]\nname = \"a\"\nstiffness = 1000.0\n"
                                         << "[[grain_material]]\nname = \"b\"\nstiffness = 1000.0\n" << second;
        return grainMaterialParameters().readAll(CaseFile::load(dir / "case.toml", caseParameters()));
    };
    const auto same = load("");
    REQUIRE(same.size() == 2);
    CHECK(same[1].contact.normk == -1000.0);  // a direct stiffness is NORMK < 0
    CHECK_THROWS_WITH(load("friction = 0.8\n"), Catch::Contains("grain_material[1].friction = 0.8") &&
                                                   Catch::Contains("run-wide") &&
                                                   Catch::Contains("grain_material[0].friction = 0.5"));
}
