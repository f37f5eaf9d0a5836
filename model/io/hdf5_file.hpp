// H5File: one open HDF5 file holding checkpoints and sampled data.
//
// Contract
// - An H5File owns exactly one HDF5 file handle; it is movable, not copyable,
//   and closes the file when destroyed. close() does the same but reports
//   failure, which a destructor cannot.
// - Files are either created fresh (truncating any existing file) and writable,
//   or opened read-only. There is no read-write reopening and no appending:
//   a checkpoint is written once, completely, then only read.
// - Datasets are dense arrays of one of the H5Element types, stored in the
//   file with exactly that element type and shape, optionally chunked and
//   compressed. Readers never need to know how a dataset was stored. A dataset
//   of floats may instead be kept to a fixed number of decimals (lossy, and
//   said so where it is asked for); every other dataset round-trips exactly.
//   A dataset may carry its unit as the string attribute "unit" (units.hpp's
//   spellings).
// - Reading checks the stored element type (class, width, signedness) against
//   the requested one and refuses to convert, so a double is never silently
//   read as an integer or vice versa, and doubles round-trip bit for bit.
// - Every failure throws std::runtime_error naming the file, the object path
//   and what went wrong; HDF5's own printing of its error stack to stderr is
//   switched off when a file is created or opened.
// - Object paths are HDF5 paths relative to the root ("a/b" == "/a/b");
//   "/" is the root group itself.
// - The serial HDF5 library is not thread-safe: use HDF5 (through this class
//   or otherwise) from one thread at a time in the whole process.
// - flush() hands data to the operating system but does not make it durable;
//   for crash-safe checkpoints write through write_atomically
//   (model/io/atomic_file.hpp) and close the file inside the writer.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace granular {

// Extent of each dimension, slowest-varying first (C order). An empty Shape is
// a scalar dataset holding one element.
using Shape = std::vector<std::size_t>;

template <class T>
concept H5Element = std::same_as<T, double> || std::same_as<T, float> || std::same_as<T, std::int64_t> ||
                    std::same_as<T, std::uint64_t> || std::same_as<T, std::int32_t> ||
                    std::same_as<T, std::uint8_t>;

template <class T>
concept H5AttributeValue = std::same_as<T, double> || std::same_as<T, std::int64_t> ||
                           std::same_as<T, std::uint64_t> || std::same_as<T, std::string>;

// A dataset as read back: the values in C order and the shape they fill.
template <H5Element T>
struct ShapedArray {
    std::vector<T> values;
    Shape shape;
};

struct DatasetOptions {
    // Chunked storage with the shuffle and deflate filters. Scalars and empty
    // arrays cannot be chunked and are always stored contiguously.
    bool compress = false;
    int deflate_level = 4;  // 0 (fastest) .. 9 (smallest)
    // If set (compressed floats only), each value is kept to this many decimals
    // (0 .. 9) by HDF5's scale-offset filter before deflate: a height field kept
    // to 1e-2 D packs into under half the bytes of its float32. Values must be
    // finite; what is read back lies within half a unit of the last decimal.
    std::optional<int> decimals = {};
    // If not empty, stored as the dataset's string attribute "unit".
    std::string_view unit = {};
};

class H5File {
public:
    static H5File create(const std::string& path);
    static H5File open_read(const std::string& path);

    H5File(H5File&& other) noexcept;
    H5File& operator=(H5File&& other) noexcept;
    H5File(const H5File&) = delete;
    H5File& operator=(const H5File&) = delete;
    ~H5File();

    const std::string& path() const { return path_; }
    void flush();
    void close();

    // Creates the group and any missing parents; an existing group is fine.
    void create_group(const std::string& group_path);
    bool has(const std::string& object_path) const;
    // Every dataset in the file, as absolute paths ("/a/b"), in name order.
    std::vector<std::string> datasets() const;

    // A 64-bit FNV-1a digest of the file's contents: every group and dataset
    // (its path, element kind, shape and values) and every attribute (its
    // object, name, kind and value), walked in name order, except the root
    // attributes named in skip_root_attributes (where a digest is kept).
    // Values are hashed as numbers in little-endian byte order, so the digest
    // depends neither on how datasets are stored (chunks, compression, byte
    // order) nor on the order they were written in; any changed bit of a
    // value changes it. Throws for content it cannot hash (variable-length
    // data, compound types).
    std::uint64_t content_digest(std::span<const std::string> skip_root_attributes = {}) const;

    // Missing parent groups are created. values.size() must equal the product
    // of shape; an existing object at dataset_path is an error, not replaced.
    template <H5Element T>
    void write_dataset(const std::string& dataset_path, std::span<const T> values,
                       const Shape& shape, const DatasetOptions& options = {});
    template <H5Element T>
    void write_dataset(const std::string& dataset_path, const std::vector<T>& values,
                       const Shape& shape, const DatasetOptions& options = {}) {
        write_dataset(dataset_path, std::span<const T>(values), shape, options);
    }
    template <H5Element T>
    ShapedArray<T> read_dataset(const std::string& dataset_path) const;

    // Attributes hang on the root ("/"), a group or a dataset; setting one that
    // exists replaces it. Integer literals are deliberately ambiguous here:
    // say std::int64_t{3} or std::uint64_t{3} so the stored type is a choice.
    // Strings are text and must not contain '\0'.
    void set_attribute(const std::string& object_path, const std::string& name, double value);
    void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
    void set_attribute(const std::string& object_path, const std::string& name, std::uint64_t value);
    void set_attribute(const std::string& object_path, const std::string& name,
                       std::string_view value);
    // False, not an error, when the object itself is missing.
    bool has_attribute(const std::string& object_path, const std::string& name) const;
    template <H5AttributeValue T>
    T read_attribute(const std::string& object_path, const std::string& name) const;

private:
    H5File(std::string path, std::int64_t file_id);

    std::string path_;
    std::int64_t file_id_;  // an hid_t; kept as its underlying type so this header needs no hdf5.h
};

}  // namespace granular
