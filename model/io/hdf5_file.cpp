#include "model/io/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace granular {

namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>,
              "H5File stores its hid_t as std::int64_t; this HDF5 uses another type");
static_assert(sizeof(hsize_t) == sizeof(std::size_t), "Shape extents must convert losslessly to hsize_t");

// Owns one HDF5 identifier so every early exit (all of them exceptions) releases it.
template <herr_t (*Close)(hid_t)>
class Handle {
public:
    explicit Handle(hid_t id) : id_(id) {}
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
    Handle& operator=(Handle&&) = delete;
    ~Handle() {
        if (id_ >= 0) Close(id_);
    }
    hid_t get() const { return id_; }

private:
    hid_t id_;
};

using AttributeHandle = Handle<H5Aclose>;
using DatasetHandle = Handle<H5Dclose>;
using DataspaceHandle = Handle<H5Sclose>;
using GroupHandle = Handle<H5Gclose>;
using ObjectHandle = Handle<H5Oclose>;
using PropertyListHandle = Handle<H5Pclose>;
using TypeHandle = Handle<H5Tclose>;

struct Where {
    const std::string& file;
    const std::string& object;
};

std::string describe(const Where& where) {
    return "HDF5 file '" + where.file + "', object '" + where.object + "': ";
}

// A failure this wrapper detected itself; any HDF5 error stack left over from a
// probe that was allowed to fail is unrelated and must not be quoted.
[[noreturn]] void fail(const Where& where, const std::string& what) {
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(describe(where) + what);
}

// A failure reported by an HDF5 call: quote the innermost entry of HDF5's error
// stack, which is where the real cause (errno text, missing filter, ...) is.
[[noreturn]] void fail_hdf5(const Where& where, const std::string& what) {
    std::string cause;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned depth, const H5E_error2_t* error, void* cause_out) -> herr_t {
            if (depth == 0 && error->desc != nullptr) *static_cast<std::string*>(cause_out) = error->desc;
            return 0;
        },
        &cause);
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(describe(where) + what + (cause.empty() ? "" : " (HDF5: " + cause + ")"));
}

hid_t checked(hid_t id, const Where& where, const std::string& what) {
    if (id < 0) fail_hdf5(where, what);
    return id;
}

void checked(herr_t status, const Where& where, const std::string& what) {
    if (status < 0) fail_hdf5(where, what);
}

// Done on every open rather than once, because nothing else in the process is
// entitled to assume it has already happened; it is idempotent.
void silence_hdf5_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

template <class T>
hid_t native_type() {
    if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
    else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
    else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
    else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
    else {
        static_assert(std::is_same_v<T, std::uint8_t>);
        return H5T_NATIVE_UINT8;
    }
}

std::string describe_type(hid_t type) {
    const std::string bits = std::to_string(8 * H5Tget_size(type)) + "-bit ";
    switch (H5Tget_class(type)) {
        case H5T_INTEGER:
            return bits + (H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned" : "signed") + " integer";
        case H5T_FLOAT: return bits + "float";
        case H5T_STRING: return "string";
        default: return "non-numeric type";
    }
}

// Same class, width, precision and signedness: HDF5 may still swap bytes, which is
// exact, but any conversion that can change a value (int <-> float, narrowing,
// sign reinterpretation) is refused.
bool same_numeric_kind(hid_t stored, hid_t wanted) {
    const H5T_class_t stored_class = H5Tget_class(stored);
    if (stored_class != H5Tget_class(wanted) || H5Tget_size(stored) != H5Tget_size(wanted)) return false;
    if (stored_class == H5T_INTEGER) return H5Tget_sign(stored) == H5Tget_sign(wanted);
    if (stored_class == H5T_FLOAT) return H5Tget_precision(stored) == H5Tget_precision(wanted);
    return false;
}

std::string shape_text(const Shape& shape) {
    std::string text = "[";
    for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
    return text + "]";
}

std::size_t element_count(const Shape& shape, const Where& where) {
    std::size_t count = 1;
    for (const std::size_t extent : shape) {
        if (extent != 0 && count > std::numeric_limits<std::size_t>::max() / extent)
            fail(where, "shape " + shape_text(shape) + " has more elements than fit in memory");
        count *= extent;
    }
    return count;
}

// Chunks are kept near 1 MiB: large enough that deflate finds redundancy and
// per-chunk overhead is negligible, small enough to fit HDF5's default chunk
// cache. Halving the slowest dimensions first keeps contiguous rows together.
std::vector<hsize_t> chunk_extents(const std::vector<hsize_t>& extents, std::size_t element_size) {
    constexpr hsize_t target_chunk_bytes = hsize_t{1} << 20;
    std::vector<hsize_t> chunk = extents;
    const auto chunk_bytes = [&] {
        hsize_t bytes = element_size;
        for (const hsize_t extent : chunk) bytes *= extent;
        return bytes;
    };
    for (std::size_t dim = 0; dim < chunk.size(); ++dim)
        while (chunk[dim] > 1 && chunk_bytes() > target_chunk_bytes) chunk[dim] = (chunk[dim] + 1) / 2;
    return chunk;
}

// A file access list with a strong close degree: close() then really closes
// the file even if some object handle leaked, so a caller may fsync and rename
// it right after.
PropertyListHandle closing_strongly(const Where& where) {
    PropertyListHandle file_access(checked(H5Pcreate(H5P_FILE_ACCESS), where, "cannot create file access list"));
    checked(H5Pset_fclose_degree(file_access.get(), H5F_CLOSE_STRONG), where, "cannot set close degree");
    return file_access;
}

PropertyListHandle creating_missing_parents(const Where& where) {
    PropertyListHandle link_creation(checked(H5Pcreate(H5P_LINK_CREATE), where, "cannot create link property list"));
    checked(H5Pset_create_intermediate_group(link_creation.get(), 1), where,
            "cannot request creation of parent groups");
    return link_creation;
}

// Absolute paths of each ancestor and the object itself: "a/b" -> "/a", "/a/b".
std::vector<std::string> path_prefixes(const std::string& object_path) {
    std::vector<std::string> prefixes;
    std::string prefix;
    std::size_t start = 0;
    while (start <= object_path.size()) {
        const std::size_t slash = std::min(object_path.find('/', start), object_path.size());
        if (slash > start) {
            prefix += "/" + object_path.substr(start, slash - start);
            prefixes.push_back(prefix);
        }
        start = slash + 1;
    }
    return prefixes;
}

std::string read_string_attribute(hid_t attribute, hid_t stored_type, const Where& where,
                                  const std::string& what) {
    const htri_t variable_length = H5Tis_variable_str(stored_type);
    if (variable_length < 0) fail_hdf5(where, what + ": cannot inspect string type");
    if (variable_length > 0) {
        TypeHandle memory_type(checked(H5Tcopy(H5T_C_S1), where, what + ": cannot create string type"));
        checked(H5Tset_size(memory_type.get(), H5T_VARIABLE), where, what + ": cannot create string type");
        checked(H5Tset_cset(memory_type.get(), H5Tget_cset(stored_type)), where,
                what + ": cannot create string type");
        char* text = nullptr;
        checked(H5Aread(attribute, memory_type.get(), &text), where, what + ": cannot read");
        std::string value = text != nullptr ? text : "";
        H5free_memory(text);
        return value;
    }
    // Reading with the stored type itself means HDF5 performs no conversion.
    std::string buffer(H5Tget_size(stored_type), '\0');
    checked(H5Aread(attribute, stored_type, buffer.data()), where, what + ": cannot read");
    buffer.resize(std::min(buffer.find('\0'), buffer.size()));
    if (H5Tget_strpad(stored_type) == H5T_STR_SPACEPAD) buffer.erase(buffer.find_last_not_of(' ') + 1);
    return buffer;
}

}  // namespace

H5File::H5File(std::string path, std::int64_t file_id) : path_(std::move(path)), file_id_(file_id) {}

H5File H5File::create(const std::string& path) {
    silence_hdf5_error_printing();
    const std::string root = "/";
    const Where where{path, root};
    const PropertyListHandle file_access = closing_strongly(where);
    const hid_t id =
        checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, file_access.get()), where, "cannot create file");
    return H5File(path, id);
}

H5File H5File::open_read(const std::string& path) {
    silence_hdf5_error_printing();
    const std::string root = "/";
    const Where where{path, root};
    const PropertyListHandle file_access = closing_strongly(where);
    const hid_t id =
        checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, file_access.get()), where, "cannot open file for reading");
    return H5File(path, id);
}

H5File::H5File(H5File&& other) noexcept
    : path_(std::move(other.path_)), file_id_(std::exchange(other.file_id_, H5I_INVALID_HID)) {}

H5File& H5File::operator=(H5File&& other) noexcept {
    if (this != &other) {
        if (file_id_ >= 0) H5Fclose(file_id_);
        path_ = std::move(other.path_);
        file_id_ = std::exchange(other.file_id_, H5I_INVALID_HID);
    }
    return *this;
}

H5File::~H5File() {
    // A destructor cannot report; callers who must know the file is complete
    // call close() first.
    if (file_id_ >= 0 && H5Fclose(file_id_) < 0) H5Eclear2(H5E_DEFAULT);
}

void H5File::flush() {
    const std::string root = "/";
    const Where where{path_, root};
    if (file_id_ < 0) fail(where, "file is closed");
    checked(H5Fflush(file_id_, H5F_SCOPE_GLOBAL), where, "cannot flush file");
}

void H5File::close() {
    if (file_id_ < 0) return;
    const std::string root = "/";
    const Where where{path_, root};
    checked(H5Fclose(std::exchange(file_id_, H5I_INVALID_HID)), where, "cannot close file");
}

bool H5File::has(const std::string& object_path) const {
    const Where where{path_, object_path};
    if (file_id_ < 0) fail(where, "file is closed");
    // H5Lexists errors instead of answering when a parent is missing or is not a
    // group, so each level is probed in turn and any failure means "absent".
    for (const std::string& prefix : path_prefixes(object_path)) {
        if (H5Lexists(file_id_, prefix.c_str(), H5P_DEFAULT) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            return false;
        }
    }
    // The link may still be a dangling soft link.
    const htri_t exists = H5Oexists_by_name(file_id_, object_path.empty() ? "/" : object_path.c_str(), H5P_DEFAULT);
    if (exists < 0) H5Eclear2(H5E_DEFAULT);
    return exists > 0;
}

void H5File::create_group(const std::string& group_path) {
    const Where where{path_, group_path};
    if (has(group_path)) {
        ObjectHandle existing(checked(H5Oopen(file_id_, group_path.c_str(), H5P_DEFAULT), where, "cannot open object"));
        if (H5Iget_type(existing.get()) != H5I_GROUP) fail(where, "exists and is not a group");
        return;
    }
    const PropertyListHandle link_creation = creating_missing_parents(where);
    GroupHandle group(checked(H5Gcreate2(file_id_, group_path.c_str(), link_creation.get(), H5P_DEFAULT, H5P_DEFAULT),
                              where, "cannot create group"));
}

template <H5Element T>
void H5File::write_dataset(const std::string& dataset_path, std::span<const T> values, const Shape& shape,
                           const DatasetOptions& options) {
    const Where where{path_, dataset_path};
    const std::size_t count = element_count(shape, where);
    if (count != values.size())
        fail(where, "shape " + shape_text(shape) + " holds " + std::to_string(count) + " elements but " +
                        std::to_string(values.size()) + " values were given");
    if (has(dataset_path)) fail(where, "an object already exists at this path; datasets are never overwritten");
    if (options.compress && (options.deflate_level < 0 || options.deflate_level > 9))
        fail(where, "deflate level " + std::to_string(options.deflate_level) + " is outside 0..9");
    if (options.decimals) {
        if (!std::is_floating_point_v<T>) fail(where, "decimals apply to floating-point datasets only");
        if (!options.compress) fail(where, "decimals apply to compressed datasets only");
        if (*options.decimals < 0 || *options.decimals > 9)
            fail(where, "decimals " + std::to_string(*options.decimals) + " is outside 0..9");
        if constexpr (std::is_floating_point_v<T>)
            for (const T v : values)
                if (!std::isfinite(v)) fail(where, "a value kept to fixed decimals must be finite");
    }

    const std::vector<hsize_t> extents(shape.begin(), shape.end());
    DataspaceHandle space(checked(shape.empty() ? H5Screate(H5S_SCALAR)
                                                : H5Screate_simple(static_cast<int>(extents.size()), extents.data(),
                                                                   nullptr),
                                  where, "cannot create dataspace for shape " + shape_text(shape)));

    PropertyListHandle creation(checked(H5Pcreate(H5P_DATASET_CREATE), where, "cannot create dataset property list"));
    if (options.compress && !shape.empty() && count > 0) {
        if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) fail(where, "this HDF5 library has no deflate filter");
        const std::vector<hsize_t> chunk = chunk_extents(extents, sizeof(T));
        checked(H5Pset_chunk(creation.get(), static_cast<int>(chunk.size()), chunk.data()), where,
                "cannot set chunking");
        if (options.decimals) {
            // Scale-offset stores round(v * 10^decimals) minus the chunk's
            // minimum in as few bits as the chunk's range needs.
            if (H5Zfilter_avail(H5Z_FILTER_SCALEOFFSET) <= 0)
                fail(where, "this HDF5 library has no scale-offset filter");
            checked(H5Pset_scaleoffset(creation.get(), H5Z_SO_FLOAT_DSCALE, *options.decimals), where,
                    "cannot enable scale-offset filter");
        } else {
            // Shuffle groups the bytes of equal significance, which is what lets
            // deflate compress slowly varying numbers well.
            checked(H5Pset_shuffle(creation.get()), where, "cannot enable shuffle filter");
        }
        checked(H5Pset_deflate(creation.get(), static_cast<unsigned>(options.deflate_level)), where,
                "cannot enable deflate filter");
    }

    const PropertyListHandle link_creation = creating_missing_parents(where);
    // The native type is also the file type, so nothing is converted on write.
    DatasetHandle dataset(checked(H5Dcreate2(file_id_, dataset_path.c_str(), native_type<T>(), space.get(),
                                             link_creation.get(), creation.get(), H5P_DEFAULT),
                                  where, "cannot create dataset"));
    if (count > 0)
        checked(H5Dwrite(dataset.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), where,
                "cannot write dataset");
    if (!options.unit.empty()) set_attribute(dataset_path, "unit", options.unit);
}

template <H5Element T>
ShapedArray<T> H5File::read_dataset(const std::string& dataset_path) const {
    const Where where{path_, dataset_path};
    if (!has(dataset_path)) fail(where, "no such dataset");
    DatasetHandle dataset(checked(H5Dopen2(file_id_, dataset_path.c_str(), H5P_DEFAULT), where,
                                  "cannot open as a dataset"));
    TypeHandle stored_type(checked(H5Dget_type(dataset.get()), where, "cannot read element type"));
    if (!same_numeric_kind(stored_type.get(), native_type<T>()))
        fail(where, "element type mismatch: stored as " + describe_type(stored_type.get()) + ", requested " +
                        describe_type(native_type<T>()));

    DataspaceHandle space(checked(H5Dget_space(dataset.get()), where, "cannot read dataspace"));
    if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) fail(where, "dataset has a null dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail_hdf5(where, "cannot read rank");
    std::vector<hsize_t> extents(static_cast<std::size_t>(rank));
    if (rank > 0) checked(H5Sget_simple_extent_dims(space.get(), extents.data(), nullptr), where, "cannot read shape");

    ShapedArray<T> result;
    result.shape.assign(extents.begin(), extents.end());
    result.values.resize(element_count(result.shape, where));
    if (!result.values.empty())
        checked(H5Dread(dataset.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, result.values.data()), where,
                "cannot read dataset");
    return result;
}

namespace {

ObjectHandle open_object(const H5File& file, std::int64_t file_id, const Where& where) {
    if (!file.has(where.object)) fail(where, "no such object");
    return ObjectHandle(checked(H5Oopen(file_id, where.object.c_str(), H5P_DEFAULT), where, "cannot open object"));
}

void write_scalar_attribute(const H5File& file, std::int64_t file_id, const Where& where, const std::string& name,
                            hid_t type, const void* value) {
    const std::string what = "attribute '" + name + "'";
    const ObjectHandle object = open_object(file, file_id, where);
    const htri_t exists = H5Aexists(object.get(), name.c_str());
    if (exists < 0) fail_hdf5(where, what + ": cannot check existence");
    if (exists > 0) checked(H5Adelete(object.get(), name.c_str()), where, what + ": cannot replace");
    DataspaceHandle scalar(checked(H5Screate(H5S_SCALAR), where, what + ": cannot create dataspace"));
    AttributeHandle attribute(
        checked(H5Acreate2(object.get(), name.c_str(), type, scalar.get(), H5P_DEFAULT, H5P_DEFAULT), where,
                what + ": cannot create"));
    checked(H5Awrite(attribute.get(), type, value), where, what + ": cannot write");
}

}  // namespace

void H5File::set_attribute(const std::string& object_path, const std::string& name, double value) {
    write_scalar_attribute(*this, file_id_, Where{path_, object_path}, name, H5T_NATIVE_DOUBLE, &value);
}

void H5File::set_attribute(const std::string& object_path, const std::string& name, std::int64_t value) {
    write_scalar_attribute(*this, file_id_, Where{path_, object_path}, name, H5T_NATIVE_INT64, &value);
}

void H5File::set_attribute(const std::string& object_path, const std::string& name, std::uint64_t value) {
    write_scalar_attribute(*this, file_id_, Where{path_, object_path}, name, H5T_NATIVE_UINT64, &value);
}

void H5File::set_attribute(const std::string& object_path, const std::string& name, std::string_view value) {
    const Where where{path_, object_path};
    if (value.find('\0') != std::string_view::npos)
        fail(where, "attribute '" + name + "': string contains '\\0', which HDF5 strings cannot hold");
    // Fixed length, NUL-terminated, UTF-8: the layout every HDF5 reader understands.
    const std::string text(value);
    TypeHandle type(checked(H5Tcopy(H5T_C_S1), where, "cannot create string type"));
    checked(H5Tset_size(type.get(), text.size() + 1), where, "cannot size string type");
    checked(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), where, "cannot set string padding");
    checked(H5Tset_cset(type.get(), H5T_CSET_UTF8), where, "cannot set string character set");
    write_scalar_attribute(*this, file_id_, where, name, type.get(), text.c_str());
}

bool H5File::has_attribute(const std::string& object_path, const std::string& name) const {
    const Where where{path_, object_path};
    if (!has(object_path)) return false;
    const ObjectHandle object = open_object(*this, file_id_, where);
    const htri_t exists = H5Aexists(object.get(), name.c_str());
    if (exists < 0) fail_hdf5(where, "attribute '" + name + "': cannot check existence");
    return exists > 0;
}

template <H5AttributeValue T>
T H5File::read_attribute(const std::string& object_path, const std::string& name) const {
    const Where where{path_, object_path};
    const std::string what = "attribute '" + name + "'";
    const ObjectHandle object = open_object(*this, file_id_, where);
    const htri_t exists = H5Aexists(object.get(), name.c_str());
    if (exists < 0) fail_hdf5(where, what + ": cannot check existence");
    if (exists == 0) fail(where, what + ": no such attribute");
    AttributeHandle attribute(checked(H5Aopen(object.get(), name.c_str(), H5P_DEFAULT), where, what + ": cannot open"));
    DataspaceHandle space(checked(H5Aget_space(attribute.get()), where, what + ": cannot read dataspace"));
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(where, what + ": not a single value");
    TypeHandle stored_type(checked(H5Aget_type(attribute.get()), where, what + ": cannot read type"));

    if constexpr (std::is_same_v<T, std::string>) {
        if (H5Tget_class(stored_type.get()) != H5T_STRING)
            fail(where, what + ": type mismatch: stored as " + describe_type(stored_type.get()) + ", requested string");
        return read_string_attribute(attribute.get(), stored_type.get(), where, what);
    } else {
        if (!same_numeric_kind(stored_type.get(), native_type<T>()))
            fail(where, what + ": type mismatch: stored as " + describe_type(stored_type.get()) + ", requested " +
                            describe_type(native_type<T>()));
        T value{};
        checked(H5Aread(attribute.get(), native_type<T>(), &value), where, what + ": cannot read");
        return value;
    }
}

namespace {

// Every link below the root, as absolute paths in name order (depth first).
std::vector<std::string> linked_paths(std::int64_t file_id, const Where& where) {
    std::vector<std::string> paths;
    checked(H5Lvisit(
                file_id, H5_INDEX_NAME, H5_ITER_INC,
                [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                    static_cast<std::vector<std::string>*>(out)->push_back(std::string("/") + name);
                    return 0;
                },
                &paths),
            where, "cannot walk the file's links");
    return paths;
}

// 64-bit FNV-1a (Fowler, Noll, Vo): not cryptographic, but any single changed
// bit changes the digest, which is what a damaged file needs.
class Fnv1a {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
    }
    void number(std::uint64_t v) {
        unsigned char b[8];
        for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(v >> (8 * k));
        bytes(b, 8);
    }
    void text(std::string_view t) {
        number(t.size());
        bytes(t.data(), t.size());
    }
    // Elements of `width` bytes in native order, hashed little-endian.
    void elements(const std::vector<unsigned char>& data, std::size_t width) {
        if constexpr (std::endian::native == std::endian::little) {
            bytes(data.data(), data.size());
        } else {
            std::vector<unsigned char> swapped(data);
            for (std::size_t at = 0; at + width <= swapped.size(); at += width)
                std::reverse(swapped.begin() + static_cast<std::ptrdiff_t>(at),
                             swapped.begin() + static_cast<std::ptrdiff_t>(at + width));
            bytes(swapped.data(), swapped.size());
        }
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 14695981039346656037ull;
};

// The kind of a stored numeric type (class, width, signedness); false, with
// nothing hashed, for strings and other classes.
bool hash_numeric_kind(Fnv1a& h, hid_t stored) {
    const H5T_class_t type_class = H5Tget_class(stored);
    if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) return false;
    h.number(static_cast<std::uint64_t>(type_class));
    h.number(H5Tget_size(stored));
    if (type_class == H5T_INTEGER) h.number(H5Tget_sign(stored) == H5T_SGN_NONE ? 0 : 1);
    return true;
}

void hash_attributes(Fnv1a& h, hid_t object, const Where& where, std::span<const std::string> skip) {
    // The names first, and the values outside HDF5's callback, through which
    // no exception may pass.
    std::vector<std::string> names;
    hsize_t index = 0;
    checked(H5Aiterate2(
                object, H5_INDEX_NAME, H5_ITER_INC, &index,
                [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
                    static_cast<std::vector<std::string>*>(out)->push_back(name);
                    return 0;
                },
                &names),
            where, "cannot walk the attributes");
    for (const std::string& name : names) {
        if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
        const std::string what = "attribute '" + name + "'";
        AttributeHandle attribute(checked(H5Aopen(object, name.c_str(), H5P_DEFAULT), where, what + ": cannot open"));
        TypeHandle stored(checked(H5Aget_type(attribute.get()), where, what + ": cannot read type"));
        DataspaceHandle space(checked(H5Aget_space(attribute.get()), where, what + ": cannot read dataspace"));
        if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(where, what + ": not a single value");
        h.text(name);
        if (H5Tget_class(stored.get()) == H5T_STRING) {
            h.number(static_cast<std::uint64_t>(H5T_STRING));
            h.text(read_string_attribute(attribute.get(), stored.get(), where, what));
            continue;
        }
        if (!hash_numeric_kind(h, stored.get()))
            fail(where, what + ": the digest cannot hash a value of " + describe_type(stored.get()));
        TypeHandle memory(checked(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), where, what + ": cannot map type"));
        const std::size_t width = H5Tget_size(memory.get());
        std::vector<unsigned char> value(width);
        checked(H5Aread(attribute.get(), memory.get(), value.data()), where, what + ": cannot read");
        h.elements(value, width);
    }
}

void hash_dataset(Fnv1a& h, hid_t dataset, const Where& where) {
    TypeHandle stored(checked(H5Dget_type(dataset), where, "cannot read element type"));
    DataspaceHandle space(checked(H5Dget_space(dataset), where, "cannot read dataspace"));
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail_hdf5(where, "cannot read rank");
    std::vector<hsize_t> extents(static_cast<std::size_t>(rank));
    if (rank > 0) checked(H5Sget_simple_extent_dims(space.get(), extents.data(), nullptr), where, "cannot read shape");
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    if (points < 0) fail_hdf5(where, "cannot count the elements");
    h.number(static_cast<std::uint64_t>(rank));
    for (const hsize_t e : extents) h.number(e);

    const H5T_class_t type_class = H5Tget_class(stored.get());
    hid_t memory_type = -1;
    std::optional<TypeHandle> native;
    if (hash_numeric_kind(h, stored.get())) {
        native.emplace(checked(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), where, "cannot map element type"));
        memory_type = native->get();
    } else if (type_class == H5T_STRING && H5Tis_variable_str(stored.get()) == 0) {
        h.number(static_cast<std::uint64_t>(H5T_STRING));
        h.number(H5Tget_size(stored.get()));
        memory_type = stored.get();  // fixed-length text: its bytes as stored
    } else {
        fail(where, "the digest cannot hash a dataset of " + describe_type(stored.get()));
    }
    const std::size_t width = H5Tget_size(memory_type);
    std::vector<unsigned char> values(static_cast<std::size_t>(points) * width);
    if (!values.empty())
        checked(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), where,
                "cannot read dataset");
    h.elements(values, type_class == H5T_STRING ? 1 : width);
}

}  // namespace

std::vector<std::string> H5File::datasets() const {
    const std::string root = "/";
    const Where where{path_, root};
    if (file_id_ < 0) fail(where, "file is closed");
    std::vector<std::string> found;
    for (const std::string& path : linked_paths(file_id_, where)) {
        const Where at{path_, path};
        ObjectHandle object(checked(H5Oopen(file_id_, path.c_str(), H5P_DEFAULT), at, "cannot open object"));
        if (H5Iget_type(object.get()) == H5I_DATASET) found.push_back(path);
    }
    return found;
}

std::uint64_t H5File::content_digest(std::span<const std::string> skip_root_attributes) const {
    const std::string root = "/";
    const Where where{path_, root};
    if (file_id_ < 0) fail(where, "file is closed");
    Fnv1a h;
    {
        ObjectHandle object(checked(H5Oopen(file_id_, "/", H5P_DEFAULT), where, "cannot open the root group"));
        h.text("group /");
        hash_attributes(h, object.get(), where, skip_root_attributes);
    }
    for (const std::string& path : linked_paths(file_id_, where)) {
        const Where at{path_, path};
        ObjectHandle object(checked(H5Oopen(file_id_, path.c_str(), H5P_DEFAULT), at, "cannot open object"));
        const H5I_type_t type = H5Iget_type(object.get());
        if (type != H5I_GROUP && type != H5I_DATASET) fail(at, "the digest cannot hash an object of this kind");
        h.text((type == H5I_GROUP ? "group " : "dataset ") + path);
        hash_attributes(h, object.get(), at, {});
        if (type == H5I_DATASET) hash_dataset(h, object.get(), at);
    }
    return h.value();
}

#define GRANULAR_H5_INSTANTIATE_DATASET(T)                                                                 \
    template void H5File::write_dataset<T>(const std::string&, std::span<const T>, const Shape&,         \
                                           const DatasetOptions&);                                         \
    template ShapedArray<T> H5File::read_dataset<T>(const std::string&) const;
GRANULAR_H5_INSTANTIATE_DATASET(double)
GRANULAR_H5_INSTANTIATE_DATASET(float)
GRANULAR_H5_INSTANTIATE_DATASET(std::int64_t)
GRANULAR_H5_INSTANTIATE_DATASET(std::uint64_t)
GRANULAR_H5_INSTANTIATE_DATASET(std::int32_t)
GRANULAR_H5_INSTANTIATE_DATASET(std::uint8_t)
#undef GRANULAR_H5_INSTANTIATE_DATASET

template double H5File::read_attribute<double>(const std::string&, const std::string&) const;
template std::int64_t H5File::read_attribute<std::int64_t>(const std::string&, const std::string&) const;
template std::uint64_t H5File::read_attribute<std::uint64_t>(const std::string&, const std::string&) const;
template std::string H5File::read_attribute<std::string>(const std::string&, const std::string&) const;

}  // namespace granular
