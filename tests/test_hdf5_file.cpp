// Tests of H5File (model/io/hdf5_file.hpp) and write_atomically (model/io/atomic_file.hpp).
#include "model/io/atomic_file.hpp"
#include "model/io/hdf5_file.hpp"
#include "support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace granular {
namespace {

namespace fs = std::filesystem;

using testing::file_names_in;
using testing::read_text;
using testing::TempFolder;

std::string message_of_failure(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::runtime_error& error) {
        return error.what();
    }
    return "<no exception thrown>";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t product(const Shape& shape) {
    std::size_t count = 1;
    for (const std::size_t extent : shape) count *= extent;
    return count;
}

// Distinct values that include both extremes of the type, so truncation or a
// sign mix-up anywhere would show.
template <class T>
std::vector<T> sample_values(std::size_t count) {
    std::vector<T> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        if constexpr (std::is_floating_point_v<T>)
            values[i] = static_cast<T>(std::sin(static_cast<double>(i)) * 1e3 / (1.0 + static_cast<double>(i)));
        else
            values[i] = static_cast<T>(i * 37 + 11);
    }
    if (count > 0) values.front() = std::numeric_limits<T>::lowest();
    if (count > 1) values.back() = std::numeric_limits<T>::max();
    return values;
}

template <class T>
class H5FileRoundTrip : public ::testing::Test {
protected:
    TempFolder scratch;
};

using ElementTypes = ::testing::Types<double, float, std::int64_t, std::uint64_t, std::int32_t, std::uint8_t>;
TYPED_TEST_SUITE(H5FileRoundTrip, ElementTypes);

TYPED_TEST(H5FileRoundTrip, PreservesValuesAndShapeIn1D2D3D) {
    const std::string path = this->scratch.str("round_trip.h5");
    const std::vector<Shape> shapes = {{7}, {3, 4}, {2, 3, 5}};
    {
        H5File file = H5File::create(path);
        for (std::size_t i = 0; i < shapes.size(); ++i)
            file.write_dataset("data/rank" + std::to_string(i + 1), sample_values<TypeParam>(product(shapes[i])),
                               shapes[i]);
        file.close();
    }
    const H5File file = H5File::open_read(path);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        const ShapedArray<TypeParam> read = file.read_dataset<TypeParam>("data/rank" + std::to_string(i + 1));
        EXPECT_EQ(read.shape, shapes[i]);
        EXPECT_EQ(read.values, sample_values<TypeParam>(product(shapes[i])));
    }
}

TYPED_TEST(H5FileRoundTrip, CompressedStorageReadsBackTheSameAsContiguous) {
    const std::string path = this->scratch.str("compressed.h5");
    const Shape shape = {2, 3, 5};
    const std::vector<TypeParam> values = sample_values<TypeParam>(product(shape));
    {
        H5File file = H5File::create(path);
        file.write_dataset("plain", values, shape);
        file.write_dataset("packed", values, shape, {.compress = true, .deflate_level = 9});
    }
    const H5File file = H5File::open_read(path);
    const ShapedArray<TypeParam> plain = file.read_dataset<TypeParam>("plain");
    const ShapedArray<TypeParam> packed = file.read_dataset<TypeParam>("packed");
    EXPECT_EQ(packed.shape, shape);
    EXPECT_EQ(packed.values, values);
    EXPECT_EQ(plain.values, packed.values);
}

class H5FileTest : public ::testing::Test {
protected:
    TempFolder scratch;
};

std::vector<double> special_doubles() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {0.0,
            -0.0,
            inf,
            -inf,
            std::numeric_limits<double>::quiet_NaN(),
            std::numeric_limits<double>::denorm_min(),
            -std::numeric_limits<double>::denorm_min(),
            std::bit_cast<double>(std::uint64_t{0x000F'FFFF'FFFF'FFFF}),  // largest denormal
            std::numeric_limits<double>::min(),
            1e-300,
            -1e-300,
            std::numeric_limits<double>::max(),
            std::numeric_limits<double>::lowest(),
            std::numeric_limits<double>::epsilon(),
            0.1,
            1.0 / 3.0,
            std::numbers::pi};
}

void expect_same_bits(const std::vector<double>& expected, const std::vector<double>& actual) {
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(expected[i]), std::bit_cast<std::uint64_t>(actual[i])) << "index " << i;
}

TEST_F(H5FileTest, DoublesRoundTripBitForBitIncludingSpecialValues) {
    const std::string path = scratch.str("special.h5");
    const std::vector<double> values = special_doubles();
    {
        H5File file = H5File::create(path);
        file.write_dataset("plain", values, {values.size()});
        file.write_dataset("packed", values, {values.size()}, {.compress = true});
        for (std::size_t i = 0; i < values.size(); ++i) file.set_attribute("/", "value" + std::to_string(i), values[i]);
    }
    const H5File file = H5File::open_read(path);
    expect_same_bits(values, file.read_dataset<double>("plain").values);
    expect_same_bits(values, file.read_dataset<double>("packed").values);
    std::vector<double> attributes;
    for (std::size_t i = 0; i < values.size(); ++i)
        attributes.push_back(file.read_attribute<double>("/", "value" + std::to_string(i)));
    expect_same_bits(values, attributes);
}

TEST_F(H5FileTest, CompressedDatasetSpanningSeveralChunksRoundTrips) {
    const std::string path = scratch.str("chunks.h5");
    const Shape shape = {1000, 301};  // ~2.4 MB of doubles: several chunks, the last one partial
    const std::vector<double> values = sample_values<double>(product(shape));
    {
        H5File file = H5File::create(path);
        file.write_dataset("field", values, shape, {.compress = true});
    }
    const ShapedArray<double> read = H5File::open_read(path).read_dataset<double>("field");
    EXPECT_EQ(read.shape, shape);
    expect_same_bits(values, read.values);
}

TEST_F(H5FileTest, CompressedFileIsSmallerThanUncompressedForCompressibleArray) {
    std::vector<std::int64_t> ramp(200'000);
    for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = static_cast<std::int64_t>(i / 16);
    const std::string plain_path = scratch.str("plain.h5");
    const std::string packed_path = scratch.str("packed.h5");
    H5File::create(plain_path).write_dataset("ramp", ramp, {ramp.size()});
    H5File::create(packed_path).write_dataset("ramp", ramp, {ramp.size()}, {.compress = true});
    EXPECT_LT(fs::file_size(packed_path) * 10, fs::file_size(plain_path));
    EXPECT_EQ(H5File::open_read(packed_path).read_dataset<std::int64_t>("ramp").values, ramp);
}

TEST_F(H5FileTest, DeflateLevelOutsideZeroToNineIsRejected) {
    H5File file = H5File::create(scratch.str("level.h5"));
    const std::vector<double> values(8, 1.0);
    const std::string message =
        message_of_failure([&] { file.write_dataset("d", values, {8}, {.compress = true, .deflate_level = 10}); });
    EXPECT_TRUE(contains(message, "deflate level 10")) << message;
    EXPECT_FALSE(file.has("d"));
}

// A height field like a point's: a standing wave of a few D plus noise in
// every bit of the mantissa, which deflate alone cannot pack.
std::vector<float> rough_field(std::size_t n) {
    std::mt19937 noise(7);
    std::uniform_real_distribution<float> jitter(-0.3F, 0.3F);
    std::vector<float> field(n * n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            field[i * n + j] = 6.0F + 2.0F * std::sin(0.3F * static_cast<float>(i)) *
                                          std::cos(0.3F * static_cast<float>(j)) + jitter(noise);
    return field;
}

TEST_F(H5FileTest, FloatsKeptToFixedDecimalsReadBackWithinHalfTheLastDecimalInFewerBytes) {
    const std::size_t n = 120;
    const std::vector<float> field = rough_field(n);
    const std::string exact_path = scratch.str("exact.h5");
    const std::string kept_path = scratch.str("kept.h5");
    H5File::create(exact_path).write_dataset<float>("h", field, {n, n}, {.compress = true, .deflate_level = 6});
    H5File::create(kept_path).write_dataset<float>("h", field, {n, n},
                                                   {.compress = true, .deflate_level = 6, .decimals = 3});
    const std::vector<float> kept = H5File::open_read(kept_path).read_dataset<float>("h").values;
    ASSERT_EQ(kept.size(), field.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < field.size(); ++k)
        worst = std::max(worst, std::abs(static_cast<double>(kept[k]) - static_cast<double>(field[k])));
    // Half a unit of the third decimal, and the float's own rounding at 8.
    EXPECT_LE(worst, 0.5e-3 + 1e-6);
    EXPECT_GT(worst, 0.0);  // it is lossy: the test would pass vacuously otherwise
    EXPECT_LT(fs::file_size(kept_path) * 10, fs::file_size(exact_path) * 6);
}

TEST_F(H5FileTest, FixedDecimalsOutsideTheirUseAreRejected) {
    H5File file = H5File::create(scratch.str("decimals.h5"));
    const std::vector<double> values(8, 1.0);
    const std::vector<std::int64_t> counts(8, 1);
    std::vector<double> with_nan = values;
    with_nan[3] = std::numeric_limits<double>::quiet_NaN();
    const auto failure = [&](const char* name, const auto& data, const DatasetOptions& options) {
        return message_of_failure([&] { file.write_dataset(name, data, {8}, options); });
    };
    EXPECT_TRUE(contains(failure("i", counts, {.compress = true, .decimals = 3}), "floating-point datasets only"));
    EXPECT_TRUE(contains(failure("u", values, {.decimals = 3}), "compressed datasets only"));
    EXPECT_TRUE(contains(failure("r", values, {.compress = true, .decimals = 10}), "decimals 10 is outside 0..9"));
    EXPECT_TRUE(contains(failure("n", with_nan, {.compress = true, .decimals = 3}), "must be finite"));
    for (const char* name : {"i", "u", "r", "n"}) EXPECT_FALSE(file.has(name)) << name;
}

TEST_F(H5FileTest, ScalarAndEmptyDatasetsRoundTrip) {
    const std::string path = scratch.str("edges.h5");
    {
        H5File file = H5File::create(path);
        file.write_dataset("scalar", std::vector<double>{2.5}, {}, {.compress = true});
        file.write_dataset("empty", std::vector<std::int32_t>{}, {0, 3}, {.compress = true});
    }
    const H5File file = H5File::open_read(path);
    const ShapedArray<double> scalar = file.read_dataset<double>("scalar");
    EXPECT_TRUE(scalar.shape.empty());
    EXPECT_EQ(scalar.values, std::vector<double>{2.5});
    const ShapedArray<std::int32_t> empty = file.read_dataset<std::int32_t>("empty");
    EXPECT_EQ(empty.shape, (Shape{0, 3}));
    EXPECT_TRUE(empty.values.empty());
}

TEST_F(H5FileTest, AttributesOfEachKindRoundTripOnRootGroupAndDataset) {
    const std::string path = scratch.str("attributes.h5");
    const std::vector<std::string> owners = {"/", "run/state", "run/state/positions"};
    {
        H5File file = H5File::create(path);
        file.create_group("run/state");
        file.write_dataset("run/state/positions", std::vector<double>{1.0, 2.0}, {2});
        for (const std::string& owner : owners) {
            file.set_attribute(owner, "time", 12.75);
            file.set_attribute(owner, "offset", std::numeric_limits<std::int64_t>::min());
            file.set_attribute(owner, "seed", std::numeric_limits<std::uint64_t>::max());
            file.set_attribute(owner, "label", "frame of " + owner + " \xC2\xB5m");
            file.set_attribute(owner, "empty", "");
        }
        // Replacing an attribute may also change its type.
        file.set_attribute("/", "time", std::int64_t{7});
    }
    const H5File file = H5File::open_read(path);
    for (const std::string& owner : owners) {
        SCOPED_TRACE(owner);
        EXPECT_TRUE(file.has_attribute(owner, "seed"));
        EXPECT_FALSE(file.has_attribute(owner, "absent"));
        if (owner != "/") {
            EXPECT_EQ(file.read_attribute<double>(owner, "time"), 12.75);
        }
        EXPECT_EQ(file.read_attribute<std::int64_t>(owner, "offset"), std::numeric_limits<std::int64_t>::min());
        EXPECT_EQ(file.read_attribute<std::uint64_t>(owner, "seed"), std::numeric_limits<std::uint64_t>::max());
        EXPECT_EQ(file.read_attribute<std::string>(owner, "label"), "frame of " + owner + " \xC2\xB5m");
        EXPECT_EQ(file.read_attribute<std::string>(owner, "empty"), "");
    }
    EXPECT_EQ(file.read_attribute<std::int64_t>("/", "time"), 7);
    EXPECT_FALSE(file.has_attribute("no/such/object", "time"));
}

TEST_F(H5FileTest, AttributeWithWrongTypeOrMissingThrowsNamingObjectAndAttribute) {
    const std::string path = scratch.str("attribute_errors.h5");
    {
        H5File file = H5File::create(path);
        file.create_group("g");
        file.set_attribute("g", "count", std::uint64_t{3});
    }
    const H5File file = H5File::open_read(path);
    const std::string wrong_type = message_of_failure([&] { file.read_attribute<std::int64_t>("g", "count"); });
    EXPECT_TRUE(contains(wrong_type, path) && contains(wrong_type, "'g'") && contains(wrong_type, "'count'") &&
                contains(wrong_type, "type mismatch"))
        << wrong_type;
    const std::string missing = message_of_failure([&] { file.read_attribute<double>("g", "mass"); });
    EXPECT_TRUE(contains(missing, "'mass'") && contains(missing, "no such attribute")) << missing;
    const std::string not_text = message_of_failure([&] { file.read_attribute<std::string>("g", "count"); });
    EXPECT_TRUE(contains(not_text, "requested string")) << not_text;
}

TEST_F(H5FileTest, StringAttributeWithNulCharacterIsRejected) {
    H5File file = H5File::create(scratch.str("nul.h5"));
    const std::string message =
        message_of_failure([&] { file.set_attribute("/", "bad", std::string_view("a\0b", 3)); });
    EXPECT_TRUE(contains(message, "'bad'")) << message;
}

TEST_F(H5FileTest, NestedGroupsAreCreatedWithTheirParents) {
    const std::string path = scratch.str("groups.h5");
    {
        H5File file = H5File::create(path);
        file.create_group("a/b/c");
        file.create_group("a/b");  // already there: fine
        file.write_dataset("x/y/data", std::vector<std::uint8_t>{1, 2, 3}, {3});
        const std::string message = message_of_failure([&] { file.create_group("x/y/data"); });
        EXPECT_TRUE(contains(message, "x/y/data") && contains(message, "not a group")) << message;
    }
    const H5File file = H5File::open_read(path);
    EXPECT_TRUE(file.has("/"));
    EXPECT_TRUE(file.has("a"));
    EXPECT_TRUE(file.has("a/b"));
    EXPECT_TRUE(file.has("/a/b/c"));
    EXPECT_TRUE(file.has("x/y"));
    EXPECT_TRUE(file.has("x/y/data"));
    EXPECT_FALSE(file.has("a/c"));
    EXPECT_FALSE(file.has("a/b/c/d/e"));
    EXPECT_FALSE(file.has("x/y/data/inside"));
}

TEST_F(H5FileTest, OpeningMissingFileThrowsNamingThePath) {
    const std::string path = scratch.str("does_not_exist.h5");
    const std::string message = message_of_failure([&] { H5File::open_read(path); });
    EXPECT_TRUE(contains(message, path)) << message;
}

TEST_F(H5FileTest, ReadingMissingDatasetThrowsNamingFileAndDataset) {
    const std::string path = scratch.str("missing_dataset.h5");
    H5File::create(path).create_group("state");
    const H5File file = H5File::open_read(path);
    const std::string message = message_of_failure([&] { file.read_dataset<double>("state/velocities"); });
    EXPECT_TRUE(contains(message, path) && contains(message, "state/velocities") && contains(message, "no such"))
        << message;
    const std::string group_as_dataset = message_of_failure([&] { file.read_dataset<double>("state"); });
    EXPECT_TRUE(contains(group_as_dataset, "'state'")) << group_as_dataset;
}

TEST_F(H5FileTest, ReadingWithWrongElementTypeThrowsNamingTheDataset) {
    const std::string path = scratch.str("wrong_type.h5");
    {
        H5File file = H5File::create(path);
        file.write_dataset("positions", std::vector<double>{1.0, 2.0}, {2});
        file.write_dataset("ids", std::vector<std::int64_t>{1, 2}, {2});
    }
    const H5File file = H5File::open_read(path);
    const std::string as_integer = message_of_failure([&] { file.read_dataset<std::int64_t>("positions"); });
    EXPECT_TRUE(contains(as_integer, path) && contains(as_integer, "positions") &&
                contains(as_integer, "stored as 64-bit float"))
        << as_integer;
    // Same width, different signedness or width, is a mismatch as well.
    EXPECT_THROW(file.read_dataset<std::uint64_t>("ids"), std::runtime_error);
    EXPECT_THROW(file.read_dataset<std::int32_t>("ids"), std::runtime_error);
    EXPECT_THROW(file.read_dataset<double>("ids"), std::runtime_error);
}

TEST_F(H5FileTest, WritesThatCannotBeHonouredAreRejected) {
    const std::string path = scratch.str("rejected.h5");
    {
        H5File file = H5File::create(path);
        const std::vector<double> five(5, 0.0);
        const std::string wrong_shape = message_of_failure([&] { file.write_dataset("d", five, {2, 3}); });
        EXPECT_TRUE(contains(wrong_shape, "'d'") && contains(wrong_shape, "[2, 3]")) << wrong_shape;
        file.write_dataset("d", five, {5});
        const std::string again = message_of_failure([&] { file.write_dataset("d", five, {5}); });
        EXPECT_TRUE(contains(again, "already exists")) << again;
    }
    H5File read_only = H5File::open_read(path);
    const std::string message = message_of_failure([&] { read_only.create_group("new"); });
    EXPECT_TRUE(contains(message, path) && contains(message, "'new'")) << message;
}

TEST_F(H5FileTest, MovedFileKeepsWorkingAndMovedFromFileReportsClosed) {
    const std::string path = scratch.str("moved.h5");
    H5File original = H5File::create(path);
    H5File moved = std::move(original);
    moved.create_group("g");
    EXPECT_TRUE(moved.has("g"));
    const std::string message = message_of_failure([&] { (void)original.has("g"); });  // NOLINT(bugprone-use-after-move)
    EXPECT_TRUE(contains(message, "closed")) << message;
    moved.close();
    EXPECT_TRUE(H5File::open_read(path).has("g"));
}

TEST_F(H5FileTest, AtomicWriteLeavesOldFileIntactAndNoTemporaryWhenWriterThrows) {
    const fs::path target = scratch.str("summary.csv");
    write_text_atomically(target, "old\n");
    EXPECT_THROW(write_atomically(target,
                                  [](const fs::path& tmp) {
                                      std::ofstream(tmp) << "half written";
                                      throw std::runtime_error("writer gave up");
                                  }),
                 std::runtime_error);
    EXPECT_EQ(read_text(target), "old\n");
    EXPECT_EQ(file_names_in(scratch.path()), std::set<std::string>{"summary.csv"});
}

TEST_F(H5FileTest, AtomicWriteReplacesContentAndLeavesNoTemporary) {
    const fs::path csv = scratch.str("summary.csv");
    write_text_atomically(csv, "old\n");
    write_text_atomically(csv, "time,energy\n0,1.5\n");
    EXPECT_EQ(read_text(csv), "time,energy\n0,1.5\n");

    const fs::path checkpoint = scratch.str("checkpoint.h5");
    for (const std::int64_t step : {1, 2}) {
        write_atomically(checkpoint, [&checkpoint, step](const fs::path& tmp) {
            EXPECT_EQ(tmp.parent_path(), checkpoint.parent_path());
            H5File file = H5File::create(tmp.string());
            file.set_attribute("/", "step", step);
            file.close();
        });
    }
    EXPECT_EQ(H5File::open_read(checkpoint.string()).read_attribute<std::int64_t>("/", "step"), 2);
    EXPECT_EQ(file_names_in(scratch.path()).size(), 2u);
}

TEST_F(H5FileTest, DatasetsListsEveryDatasetInNameOrderAndTheUnitOptionLabelsIt) {
    const std::string path = scratch.str("list.h5");
    {
        H5File file = H5File::create(path);
        file.write_dataset<double>("b/x", {1.0, 2.0}, {2}, {.unit = "D"});
        file.write_dataset<std::int32_t>("a", {3}, {1});
        file.create_group("empty");
        file.write_dataset<float>("b/c/y", {1.0f}, {1}, {.compress = true, .unit = "sqrt(D/g)"});
    }
    const H5File file = H5File::open_read(path);
    EXPECT_EQ(file.datasets(), (std::vector<std::string>{"/a", "/b/c/y", "/b/x"}));
    EXPECT_EQ(file.read_attribute<std::string>("/b/x", "unit"), "D");
    EXPECT_EQ(file.read_attribute<std::string>("/b/c/y", "unit"), "sqrt(D/g)");
    EXPECT_FALSE(file.has_attribute("/a", "unit"));
}

// Writes the same content in two orders and storages, optionally with one value changed.
void write_content(const std::string& path, bool reversed, bool compressed, double last) {
    H5File file = H5File::create(path);
    const auto first = [&] {
        file.write_dataset<double>("g/values", {0.5, 1.5, last}, {3}, {.compress = compressed, .unit = "D"});
    };
    const auto second = [&] {
        file.write_dataset<std::uint64_t>("counts", {7, 8}, {2});
        file.set_attribute("/", "name", std::string_view("scene text"));
        file.set_attribute("/", "time", 2.5);
    };
    if (reversed) {
        second();
        first();
    } else {
        first();
        second();
    }
    file.set_attribute("/", "digest", std::uint64_t{12345});  // skipped below
}

TEST_F(H5FileTest, ContentDigestIgnoresStorageOrderAndSkippedAttributesButSeesEveryBit) {
    const std::string skip = "digest";
    const auto digest = [&](const std::string& name, bool reversed, bool compressed, double last) {
        const std::string path = scratch.str(name);
        write_content(path, reversed, compressed, last);
        return H5File::open_read(path).content_digest(std::span(&skip, 1));
    };
    const std::uint64_t plain = digest("plain.h5", false, false, 2.5);
    EXPECT_EQ(digest("reversed.h5", true, true, 2.5), plain);
    EXPECT_NE(digest("changed.h5", false, false, std::nextafter(2.5, 3.0)), plain);  // the lowest bit
    EXPECT_NE(H5File::open_read(scratch.str("plain.h5")).content_digest(), plain);  // the digest attribute counts unless skipped
}

TEST_F(H5FileTest, AtomicWriteFailsWhenWriterCreatesNothing) {
    const fs::path target = scratch.str("nothing.h5");
    const std::string message = message_of_failure([&] { write_atomically(target, [](const fs::path&) {}); });
    EXPECT_TRUE(contains(message, target.string())) << message;
    EXPECT_FALSE(fs::exists(target));
}

}  // namespace
}  // namespace granular
