#pragma once
// Thin RAII layer over the HDF5 C API (docs/architecture.md rule 6): the only place in
// the solver that includes hdf5.h. Files, groups, 1D/2D datasets of double, float,
// int32 and int64, scalar and string attributes. Every failure throws hdf5::Error whose
// message names the file and the object ("snap.h5:/position: cannot read ...") and
// carries HDF5's own innermost error description. HDF5's automatic error printing is
// switched off once, so nothing is written to stderr behind the caller's back.
// Not thread-safe (the serial HDF5 build): call from one thread.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sabo::solver::io::hdf5 {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

using Id = std::int64_t;  // hid_t (int64_t in HDF5 >= 1.10), without including hdf5.h here

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
public:
    enum class Kind { File, Group, Dataset, Dataspace, Attribute, Datatype, PropertyList };
    Handle() = default;
    Handle(Id id, Kind kind) : id_(id), kind_(kind) {}
    ~Handle();
    Handle(Handle&& o) noexcept : id_(o.id_), kind_(o.kind_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Id id() const { return id_; }
    Id release() {  // gives up ownership without closing
        const Id id = id_;
        id_ = -1;
        return id;
    }

private:
    Id id_ = -1;
    Kind kind_ = Kind::File;
};

// Element types a dataset may hold (the file type follows the memory type).
template <class T>
struct IsElement : std::false_type {};
template <> struct IsElement<double> : std::true_type {};
template <> struct IsElement<float> : std::true_type {};
template <> struct IsElement<std::int32_t> : std::true_type {};
template <> struct IsElement<std::int64_t> : std::true_type {};

struct Shape {
    std::size_t rows = 0, cols = 0;  // cols = 0: a 1D dataset of `rows` values
    std::size_t size() const { return cols ? rows * cols : rows; }
};

// A group (the file's root group included). Names are paths relative to it.
class Group {
public:
    Group(Handle h, std::string file, std::string path) : h_(std::move(h)), file_(std::move(file)), path_(std::move(path)) {}

    Group createGroup(const std::string& name) const;
    Group group(const std::string& name) const;
    bool exists(const std::string& name) const;  // a link of that name is present
    std::vector<std::string> names() const;       // links in the group, in name order

    template <class T>
    void write(const std::string& name, const T* data, Shape shape) const;
    template <class T>
    void write(const std::string& name, const std::vector<T>& v) const { write(name, v.data(), {v.size(), 0}); }
    // Shape of a dataset; throws if it is missing or has more than 2 dimensions.
    Shape shape(const std::string& name) const;
    // Reads into data (exactly shape(name).size() elements, converted to T by HDF5).
    template <class T>
    void read(const std::string& name, T* data, Shape expected) const;
    template <class T>
    std::vector<T> read(const std::string& name) const {
        const Shape s = shape(name);
        std::vector<T> v(s.size());
        read(name, v.data(), s);
        return v;
    }

    void setAttribute(const std::string& name, double value) const;
    void setAttribute(const std::string& name, std::int64_t value) const;
    void setAttribute(const std::string& name, const std::string& value) const;
    void setAttribute(const std::string& name, const std::vector<double>& value) const;
    bool hasAttribute(const std::string& name) const;
    double doubleAttribute(const std::string& name) const;
    std::int64_t intAttribute(const std::string& name) const;
    std::string stringAttribute(const std::string& name) const;
    std::vector<double> doublesAttribute(const std::string& name) const;

    // "file.h5:/group/name" for messages.
    std::string where(const std::string& name = "") const;

private:
    Handle openAttribute(const std::string& name) const;
    Handle h_;
    std::string file_, path_;
};

class File {
public:
    // Creates (truncating) or opens an existing file; throws hdf5::Error naming the path.
    static File create(const std::filesystem::path& path);
    static File openReadOnly(const std::filesystem::path& path);

    const Group& root() const { return root_; }
    const std::string& name() const { return name_; }
    // Flushes and closes now (also done by the destructor), reporting failures.
    void close();

private:
    File(Handle h, std::string name);
    std::string name_;
    Group root_;
    Handle file_;
};

}  // namespace sabo::solver::io::hdf5
