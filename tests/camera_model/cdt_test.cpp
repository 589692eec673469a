// Tests the colour detection engine (camera/cdt.h): layer C bit for bit
// against a brute-force reading of the tables (inclusive bounds, segment =
// Y / 8) on random pixels and tables, at the boundaries of a box, for
// ocdtINIT and empty entries; and the channel counts behind ColorFrequency.
#include <camera/cdt.h>
#include <camera/multires.h>

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace {

using camera::CDT_CHANNELS;

// A layer M of width x height, six bands, filled from y, cr, cb functions.
struct Layer {
    int width, height;
    std::vector<std::uint8_t> bytes;
    Layer(int w, int h) : width(w), height(h), bytes(camera::MultiresLayerBytes(w, h)) {}
    std::uint8_t& At(int band, int x, int y) {
        return bytes[static_cast<std::size_t>(y) * width * 6 + band * width + x];
    }
};

// The table's meaning, read straight off the packed entries.
std::uint8_t Reference(const camera::CdtTable& table, int y, int cr, int cb) {
    std::uint8_t bits = 0;
    for (int k = 0; k < CDT_CHANNELS; ++k) {
        const std::uint32_t e = table.entry[k][y / 8];
        const int cr_min = e & 0xff, cr_max = (e >> 8) & 0xff;
        const int cb_min = (e >> 16) & 0xff, cb_max = (e >> 24) & 0xff;
        if (cr_min <= cr && cr <= cr_max && cb_min <= cb && cb <= cb_max) bits |= 1 << k;
    }
    return bits;
}

void ExpectMatchesReference(const camera::CdtTable& table, Layer& layer) {
    const camera::CdtEngine engine(table);
    std::vector<std::uint8_t> c(static_cast<std::size_t>(layer.width) * layer.height, 0xaa);
    std::uint32_t counts[CDT_CHANNELS];
    engine.Detect(layer.bytes.data(), layer.width, layer.height, 6, c.data(), counts);
    std::uint32_t expected_counts[CDT_CHANNELS] = {};
    for (int y = 0; y < layer.height; ++y) {
        for (int x = 0; x < layer.width; ++x) {
            const std::uint8_t expected =
                Reference(table, layer.At(0, x, y), layer.At(1, x, y), layer.At(2, x, y));
            ASSERT_EQ(c[static_cast<std::size_t>(y) * layer.width + x], expected)
                << "pixel " << x << "," << y << " Y " << int(layer.At(0, x, y)) << " Cr "
                << int(layer.At(1, x, y)) << " Cb " << int(layer.At(2, x, y));
            for (int k = 0; k < CDT_CHANNELS; ++k) expected_counts[k] += (expected >> k) & 1;
        }
    }
    for (int k = 0; k < CDT_CHANNELS; ++k) EXPECT_EQ(counts[k], expected_counts[k]) << k;
}

TEST(CdtTest, EntryPacksAsOCdtInfoSet) {
    // OCdtInfo::Set(seg, cr_max, cr_min, cb_max, cb_min).
    EXPECT_EQ(camera::CdtEntry(230, 150, 190, 120), 0xbe78e696u);
    EXPECT_EQ(camera::CdtEntry(0x80, 0x80, 0x80, 0x80), camera::CDT_INIT);
}

TEST(CdtTest, RandomTablesAndPixelsMatchTheReference) {
    std::mt19937 random(42);
    std::uniform_int_distribution<int> level(0, 255);
    for (int round = 0; round < 20; ++round) {
        camera::CdtTable table;
        for (auto& channel : table.entry) {
            for (auto& e : channel) {
                // Mostly boxes with min <= max, some inverted ones, some INIT.
                int a = level(random), b = level(random), c = level(random), d = level(random);
                const int kind = level(random) % 8;
                if (kind < 6) {
                    if (a < b) std::swap(a, b);
                    if (c < d) std::swap(c, d);
                }
                e = kind == 7 ? camera::CDT_INIT
                              : camera::CdtEntry(
                                    static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b),
                                    static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(d));
            }
        }
        Layer layer(88, 72);
        for (int y = 0; y < 72; ++y)
            for (int x = 0; x < 88; ++x)
                for (int band = 0; band < 3; ++band)
                    layer.At(band, x, y) = static_cast<std::uint8_t>(level(random));
        ExpectMatchesReference(table, layer);
    }
}

// Pixels on, just inside and just outside every edge of a box, and at the
// edges of its Y segment.
TEST(CdtTest, BoundsAreInclusive) {
    camera::CdtTable table;
    table.entry[3][10] = camera::CdtEntry(/*cr_max*/ 200, /*cr_min*/ 100, /*cb_max*/ 90,
                                          /*cb_min*/ 40);
    struct Probe {
        int y, cr, cb;
        bool hit;
    };
    const Probe probes[] = {
        {80, 100, 40, true},  {87, 200, 90, true},  {84, 150, 60, true},  {80, 99, 60, false},
        {80, 201, 60, false}, {80, 150, 39, false}, {80, 150, 91, false}, {79, 150, 60, false},
        {88, 150, 60, false}, {80, 100, 90, true},  {87, 200, 40, true},
    };
    Layer layer(88, 72);
    int n = 0;
    for (const Probe& p : probes) {
        layer.At(0, n, 0) = static_cast<std::uint8_t>(p.y);
        layer.At(1, n, 0) = static_cast<std::uint8_t>(p.cr);
        layer.At(2, n, 0) = static_cast<std::uint8_t>(p.cb);
        ++n;
    }
    const camera::CdtEngine engine(table);
    std::vector<std::uint8_t> c(88 * 72);
    std::uint32_t counts[CDT_CHANNELS];
    engine.Detect(layer.bytes.data(), 88, 72, 6, c.data(), counts);
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(c[i], probes[i].hit ? 0x08 : 0) << "probe " << i;
        EXPECT_EQ(camera::CdtMatches(table.entry[3][probes[i].y / 8],
                                     static_cast<std::uint8_t>(probes[i].cr),
                                     static_cast<std::uint8_t>(probes[i].cb)) &&
                      probes[i].y / 8 == 10,
                  probes[i].hit);
    }
    EXPECT_EQ(counts[3], 5u);
    ExpectMatchesReference(table, layer);
}

// ocdtINIT is a one-point box: only Cr = Cb = 0x80 matches; an empty
// channel (the state before any table is set) matches nothing.
TEST(CdtTest, InitMatchesOnlyGreyAndEmptyMatchesNothing) {
    camera::CdtTable table;
    for (auto& e : table.entry[0]) e = camera::CDT_INIT;
    Layer layer(88, 72);
    for (int y = 0; y < 72; ++y)
        for (int x = 0; x < 88; ++x) {
            layer.At(0, x, y) = static_cast<std::uint8_t>((x * 3) & 0xff);
            layer.At(1, x, y) = static_cast<std::uint8_t>(126 + x % 5);
            layer.At(2, x, y) = static_cast<std::uint8_t>(126 + y % 5);
        }
    const camera::CdtEngine engine(table);
    std::vector<std::uint8_t> c(88 * 72);
    std::uint32_t counts[CDT_CHANNELS];
    engine.Detect(layer.bytes.data(), 88, 72, 6, c.data(), counts);
    for (int y = 0; y < 72; ++y)
        for (int x = 0; x < 88; ++x) {
            const bool grey = layer.At(1, x, y) == 0x80 && layer.At(2, x, y) == 0x80;
            ASSERT_EQ(c[static_cast<std::size_t>(y) * 88 + x], grey ? 1 : 0) << x << "," << y;
        }
    EXPECT_GT(counts[0], 0u);
    for (int k = 1; k < CDT_CHANNELS; ++k) EXPECT_EQ(counts[k], 0u);
    EXPECT_FALSE(camera::CdtMatches(camera::CDT_EMPTY, 0xff, 0x00));
    EXPECT_FALSE(camera::CdtMatches(camera::CDT_EMPTY, 0x00, 0xff));
    EXPECT_FALSE(camera::CdtMatches(camera::CDT_EMPTY, 0x80, 0x80));
    ExpectMatchesReference(table, layer);
}

TEST(CdtTest, FullBoxMatchesEveryPixelAndFrequencySaturates) {
    camera::CdtTable table;
    for (auto& e : table.entry[7]) e = camera::CdtEntry(255, 0, 255, 0);
    Layer layer(88, 72);
    const camera::CdtEngine engine(table);
    std::vector<std::uint8_t> c(88 * 72);
    std::uint32_t counts[CDT_CHANNELS];
    engine.Detect(layer.bytes.data(), 88, 72, 6, c.data(), counts);
    EXPECT_EQ(counts[7], 88u * 72u);
    EXPECT_EQ(camera::ColorFrequencyOf(counts[7]), 255);  // 6336 / 16 = 396, saturated
    EXPECT_EQ(camera::ColorFrequencyOf(160), 10);
    EXPECT_EQ(camera::ColorFrequencyOf(15), 0);
    for (std::uint8_t v : c) ASSERT_EQ(v, 0x80);
}

TEST(CdtTest, RejectsBadLayers) {
    const camera::CdtEngine engine;
    std::vector<std::uint8_t> layer(camera::MultiresLayerBytes(88, 72)), c(88 * 72);
    std::uint32_t counts[CDT_CHANNELS];
    EXPECT_THROW(engine.Detect(nullptr, 88, 72, 6, c.data(), counts), std::invalid_argument);
    EXPECT_THROW(engine.Detect(layer.data(), 88, 72, 2, c.data(), counts), std::invalid_argument);
    EXPECT_THROW(engine.Detect(layer.data(), 0, 72, 6, c.data(), counts), std::invalid_argument);
}

}  // namespace
