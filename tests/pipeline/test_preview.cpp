// The build-terrain preview PNG: size, and that things are drawn where they are on the
// ground (a north-up map: a flipped axis moves the source tint into grey terrain).
#include "TestSupport.hpp"
#include "SyntheticDem.hpp"
#include "YohutagawaData.hpp"
#include "pipeline/build_terrain/Preview.hpp"
#include "terrain/Derivatives.hpp"
#include "terrain/Interpolate.hpp"
#include "terrain/PointCloud.hpp"

#include <cairo.h>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstdlib>
#include <memory>

using namespace sabo;

namespace {

struct Rgb8 {
    int r, g, b;
};

// A PNG read back with cairo.
class Png {
public:
    explicit Png(const std::filesystem::path& path)
        : s_(cairo_image_surface_create_from_png(path.string().c_str()), cairo_surface_destroy) {}
    bool ok() const { return cairo_surface_status(s_.get()) == CAIRO_STATUS_SUCCESS; }
    int width() const { return cairo_image_surface_get_width(s_.get()); }
    int height() const { return cairo_image_surface_get_height(s_.get()); }
    Rgb8 at(double x, double y) const {
        const int i = static_cast<int>(std::lround(x)), j = static_cast<int>(std::lround(y));
        REQUIRE((i >= 0 && j >= 0 && i < width() && j < height()));
        const unsigned char* row = cairo_image_surface_get_data(s_.get()) +
                                   static_cast<std::ptrdiff_t>(j) * cairo_image_surface_get_stride(s_.get());
        const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(row)[i];  // opaque ARGB32
        return {static_cast<int>(v >> 16 & 0xFF), static_cast<int>(v >> 8 & 0xFF), static_cast<int>(v & 0xFF)};
    }

private:
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s_;
};

bool grey(Rgb8 c) { return std::abs(c.r - c.g) <= 2 && std::abs(c.g - c.b) <= 2; }
std::string show(Rgb8 c) { return fmt::format("rgb({}, {}, {})", c.r, c.g, c.b); }

// The test's own north-up map transform from the frame the layout reports.
Vec2 pixel(const draw::MapLayout& l, double x, double y) {
    const double sx = l.mapWidth / l.world.width(), sy = l.mapHeight / l.world.height();
    return {l.mapLeft + (x - l.world.xmin) * sx, l.mapTop + (l.world.ymax - y) * sy};
}

constexpr double X0 = 552000, Y0 = 3141000;

Zone polygon(const std::string& name, ZoneRole role, double x0, double y0, double x1, double y1) {
    Zone z;
    z.name = name;
    z.role = role;
    z.kind = GeometryKind::Polygon;
    z.rings = {{{X0 + x0, Y0 + y0}, {X0 + x1, Y0 + y0}, {X0 + x1, Y0 + y1}, {X0 + x0, Y0 + y1}}};
    return z;
}

}  // namespace

TEST_CASE("preview draws the source where it is and the hillshade north-up", "[preview]") {
    // 400 m x 300 m on 2 m cells; hillshade dark in the northern half, bright in the south.
    const GridSpec g = test::grid(X0, Y0 + 300, 2, 200, 150);
    const Crs crs = Crs::fromUserInput("EPSG:32652");
    Heightfield dem(g, crs), shade(g, crs);
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            dem.at(i, j) = static_cast<float>(100 + 0.1 * (g.centreY(j) - Y0));
            shade.at(i, j) = j < g.ny / 2 ? 40.0f : 230.0f;
        }
    ZoneSet zones;
    zones.crs = crs;
    zones.zones.push_back(polygon("src", ZoneRole::Source, 280, 200, 380, 280));  // north-east
    Zone mp;
    mp.name = "MP";
    mp.role = ZoneRole::Monitor;
    mp.kind = GeometryKind::Point;
    mp.point = {X0 + 100, Y0 + 60};
    zones.zones.push_back(mp);
    Zone dam;
    dam.name = "dam";
    dam.role = ZoneRole::Structure;
    dam.kind = GeometryKind::Line;
    dam.line = {{X0 + 60, Y0 + 100}, {X0 + 120, Y0 + 100}};
    dam.attributes["height_m"] = 2.0;
    dam.attributes["thickness_m"] = 2.5;
    zones.zones.push_back(dam);

    const PreviewInput in{&dem, &shade, nullptr, &zones, "synthetic", 5};
    test::ScratchDir dir("preview");
    renderPreview(in, dir / "preview.png");
    CHECK_FALSE(std::filesystem::exists(dir / "preview.partial.png"));

    const draw::MapLayout l = previewLayout(in);
    const Png png(dir / "preview.png");
    REQUIRE(png.ok());
    CHECK(png.width() == 1600);
    CHECK(png.width() == l.width);
    CHECK(png.height() == l.height);
    // The frame shows the DEM extent (all zones are inside it) at one scale in x and y.
    CHECK(l.world.xmin == X0);
    CHECK(l.world.xmax == X0 + 400);
    CHECK(l.world.ymin == Y0);
    CHECK(l.world.ymax == Y0 + 300);
    CHECK(l.mapWidth / l.mapHeight == Approx(400.0 / 300.0));

    const Rgb8 inside = png.at(pixel(l, X0 + 295, Y0 + 215).x, pixel(l, X0 + 295, Y0 + 215).y);
    const Rgb8 mirroredY = png.at(pixel(l, X0 + 295, Y0 + 85).x, pixel(l, X0 + 295, Y0 + 85).y);
    const Rgb8 mirroredX = png.at(pixel(l, X0 + 105, Y0 + 215).x, pixel(l, X0 + 105, Y0 + 215).y);
    const Rgb8 north = png.at(pixel(l, X0 + 60, Y0 + 250).x, pixel(l, X0 + 60, Y0 + 250).y);
    const Rgb8 south = png.at(pixel(l, X0 + 60, Y0 + 40).x, pixel(l, X0 + 60, Y0 + 40).y);
    INFO("source interior " << show(inside) << ", y-mirrored " << show(mirroredY) << ", x-mirrored "
                            << show(mirroredX) << ", north " << show(north) << ", south " << show(south));
    CHECK(inside.r - std::max(inside.g, inside.b) > 40);  // red tint of the source
    CHECK(grey(mirroredY));
    CHECK(grey(mirroredX));
    CHECK(grey(north));
    CHECK(grey(south));
    CHECK(south.g - north.g > 80);  // the dark half of the hillshade is drawn in the north

    // The monitor marker (yellow disc) and the dam (structure purple) sit on their spots.
    const Vec2 m = pixel(l, mp.point.x, mp.point.y);
    const Rgb8 marker = png.at(m.x + 3, m.y + 3);  // inside the disc, off its cross hairs
    INFO("marker " << show(marker));
    CHECK((marker.r > 200 && marker.g > 170 && marker.b < 90));
    const Vec2 d = pixel(l, X0 + 90, Y0 + 100);
    const Rgb8 crest = png.at(d.x, d.y);
    INFO("dam " << show(crest));
    CHECK((crest.b - crest.g > 50 && crest.r - crest.g > 40));
}

TEST_CASE("preview rejects a hillshade on another grid and leaves no file on failure", "[preview]") {
    const GridSpec g = test::grid(X0, Y0 + 100, 2, 50, 50);
    Heightfield dem(g, Crs::fromUserInput("EPSG:32652"));
    GridSpec other = g;
    other.cell = 4;
    Heightfield shade(other, dem.crs());
    test::ScratchDir dir("preview");
    CHECK_THROWS_AS(renderPreview({&dem, &shade, nullptr, nullptr, "x", 5}, dir / "p.png"), std::invalid_argument);
    Heightfield sameGrid(g, dem.crs());
    CHECK_THROWS_AS(renderPreview({&dem, &sameGrid, nullptr, nullptr, "x", 5}, dir / "missing" / "p.png"),
                    std::runtime_error);
    CHECK_FALSE(std::filesystem::exists(dir / "missing"));
    CHECK_FALSE(std::filesystem::exists(dir / "p.png"));
}

TEST_CASE("preview of the Yohutagawa case puts MP and the check dam on their spots", "[preview][yohutagawa]") {
    const Heightfield dem = test::yohutagawaDem(2.0);
    const Heightfield shade = hillshade(dem);
    const auto contours = contourLines(dem, 5);
    const ZoneSet zones = test::yohutagawaZones(dem);
    const PreviewInput in{&dem, &shade, &contours, &zones, "Yohutagawa 2010 debris flow", 5};

    test::ScratchDir dir("preview");
    const auto png = dir / "preview.png";
    renderPreview(in, png);
    if (const char* keep = std::getenv("SABO_KEEP_PREVIEW"))  // to look at it: a path to copy to
        std::filesystem::copy_file(png, keep, std::filesystem::copy_options::overwrite_existing);

    const draw::MapLayout l = previewLayout(in);
    const Png image(png);
    REQUIRE(image.ok());
    CHECK(image.width() == l.width);
    CHECK(image.height() == l.height);
    // The school reaches south of the DEM: the frame grows to show it.
    CHECK(l.world.ymin < dem.grid().ymin());

    const Vec2 mp = zones.find("MP")->point;
    const Rgb8 marker = image.at(pixel(l, mp.x, mp.y).x + 3, pixel(l, mp.x, mp.y).y + 3);
    INFO("MP marker " << show(marker));
    CHECK((marker.r > 200 && marker.g > 170 && marker.b < 90));
    const auto& crest = zones.find("check_dam")->line;
    const Vec2 mid = 0.5 * (crest.front() + crest.back());
    const Rgb8 dam = image.at(pixel(l, mid.x, mid.y).x, pixel(l, mid.x, mid.y).y);
    INFO("check dam " << show(dam));
    CHECK((dam.b - dam.g > 50 && dam.r - dam.g > 40));
}
