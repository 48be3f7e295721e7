#include "solver/io/Hdf5.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cstring>
#include <type_traits>

static_assert(std::is_same_v<hid_t, sabo::solver::io::hdf5::Id>, "hid_t must be 64-bit (HDF5 >= 1.10)");

namespace sabo::solver::io::hdf5 {
namespace {

// Switches HDF5's automatic error printing off (once) so failures surface only as
// exceptions carrying the library's message.
void silenceLibrary() {
    static const bool done = [] {
        // No clean-up of HDF5 at exit: every file is closed by its owner, and after a write
        // that failed (a full disk) the library's own clean-up tried that file again and
        // crashed the process (exit 139) after the error had been reported.
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

// The most specific description on HDF5's error stack, then clears the stack.
std::string libraryMessage() {
    std::string msg;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
            if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
            return 0;
        },
        &msg);
    H5Eclear2(H5E_DEFAULT);
    return msg.empty() ? "HDF5 error" : msg;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw Error(fmt::format("{}: {} ({})", where, what, libraryMessage()));
}

Id check(Id id, const std::string& where, const std::string& what) {
    if (id < 0) fail(where, what);
    return id;
}
void checkStatus(herr_t status, const std::string& where, const char* what) {
    if (status < 0) fail(where, what);
}

template <class T>
hid_t memType() {
    if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
    else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
    else return H5T_NATIVE_INT64;
}

// Creation properties without modification times, so the same data gives the same
// bytes (a rerun or a resumed run can be compared with cmp).
Handle untimed(hid_t cls, const std::string& where) {
    Handle p(check(H5Pcreate(cls), where, "cannot create a property list"), Handle::Kind::PropertyList);
    checkStatus(H5Pset_obj_track_times(p.id(), false), where, "cannot switch off time tracking");
    return p;
}

Handle dataspace(Shape s, const std::string& where) {
    const hsize_t dims[2] = {s.rows, s.cols};
    return {check(H5Screate_simple(s.cols ? 2 : 1, dims, nullptr), where, "cannot create a dataspace"),
            Handle::Kind::Dataspace};
}

}  // namespace

Handle::~Handle() {
    if (id_ < 0) return;
    switch (kind_) {
        case Kind::File: H5Fclose(id_); break;
        case Kind::Group: H5Gclose(id_); break;
        case Kind::Dataset: H5Dclose(id_); break;
        case Kind::Dataspace: H5Sclose(id_); break;
        case Kind::Attribute: H5Aclose(id_); break;
        case Kind::Datatype: H5Tclose(id_); break;
        case Kind::PropertyList: H5Pclose(id_); break;
    }
}

Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        Handle old(id_, kind_);  // closes the current id
        id_ = o.id_;
        kind_ = o.kind_;
        o.id_ = -1;
    }
    return *this;
}

std::string Group::where(const std::string& name) const {
    std::string p = path_;
    if (!name.empty()) p += (p == "/" ? "" : "/") + name;
    return file_ + ":" + p;
}

Group Group::createGroup(const std::string& name) const {
    const Handle gcpl = untimed(H5P_GROUP_CREATE, where(name));
    Handle g(check(H5Gcreate2(h_.id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT), where(name),
                   "cannot create group"),
             Handle::Kind::Group);
    return {std::move(g), file_, where(name).substr(file_.size() + 1)};
}

Group Group::group(const std::string& name) const {
    if (!exists(name)) throw Error(where(name) + ": no such group");
    Handle g(check(H5Gopen2(h_.id(), name.c_str(), H5P_DEFAULT), where(name), "cannot open group"),
             Handle::Kind::Group);
    return {std::move(g), file_, where(name).substr(file_.size() + 1)};
}

bool Group::exists(const std::string& name) const {
    const htri_t r = H5Lexists(h_.id(), name.c_str(), H5P_DEFAULT);
    if (r < 0) fail(where(name), "cannot query the link");
    return r > 0;
}

std::vector<std::string> Group::names() const {
    std::vector<std::string> out;
    herr_t s = H5Literate(
        h_.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
            static_cast<std::vector<std::string>*>(data)->push_back(name);
            return 0;
        },
        &out);
    checkStatus(s, where(), "cannot list the group");
    return out;
}

template <class T>
void Group::write(const std::string& name, const T* data, Shape shape) const {
    static_assert(IsElement<T>::value, "unsupported HDF5 element type");
    const std::string w = where(name);
    Handle space = dataspace(shape, w);
    const Handle dcpl = untimed(H5P_DATASET_CREATE, w);
    Handle set(check(H5Dcreate2(h_.id(), name.c_str(), memType<T>(), space.id(), H5P_DEFAULT, dcpl.id(),
                                H5P_DEFAULT),
                     w, "cannot create dataset"),
               Handle::Kind::Dataset);
    if (shape.size() > 0) checkStatus(H5Dwrite(set.id(), memType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), w, "cannot write dataset");
}

Shape Group::shape(const std::string& name) const {
    const std::string w = where(name);
    if (!exists(name)) throw Error(w + ": no such dataset");
    Handle set(check(H5Dopen2(h_.id(), name.c_str(), H5P_DEFAULT), w, "cannot open dataset"), Handle::Kind::Dataset);
    Handle space(check(H5Dget_space(set.id()), w, "cannot read the dataspace"), Handle::Kind::Dataspace);
    const int rank = H5Sget_simple_extent_ndims(space.id());
    if (rank < 1 || rank > 2) throw Error(fmt::format("{}: expected a 1D or 2D dataset (rank {})", w, rank));
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    return {std::size_t(dims[0]), rank == 2 ? std::size_t(dims[1]) : 0};
}

template <class T>
void Group::read(const std::string& name, T* data, Shape expected) const {
    static_assert(IsElement<T>::value, "unsupported HDF5 element type");
    const std::string w = where(name);
    const Shape s = shape(name);
    if (s.rows != expected.rows || s.cols != expected.cols)
        throw Error(fmt::format("{}: shape {} x {} where {} x {} was expected", w, s.rows, s.cols, expected.rows,
                                expected.cols));
    Handle set(check(H5Dopen2(h_.id(), name.c_str(), H5P_DEFAULT), w, "cannot open dataset"), Handle::Kind::Dataset);
    if (s.size() > 0) checkStatus(H5Dread(set.id(), memType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), w, "cannot read dataset");
}

#define SABO_HDF5_INSTANTIATE(T)                                                   \
    template void Group::write<T>(const std::string&, const T*, Shape) const;     \
    template void Group::read<T>(const std::string&, T*, Shape) const;
SABO_HDF5_INSTANTIATE(double)
SABO_HDF5_INSTANTIATE(float)
SABO_HDF5_INSTANTIATE(std::int32_t)
SABO_HDF5_INSTANTIATE(std::int64_t)
#undef SABO_HDF5_INSTANTIATE

namespace {
template <class T>
void writeAttribute(Id obj, const std::string& w, const std::string& name, const T* v, std::size_t n, hid_t type) {
    const hsize_t dims[1] = {n};
    Handle space(check(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), w, "cannot create a dataspace"),
                 Handle::Kind::Dataspace);
    if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
    Handle a(check(H5Acreate2(obj, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT), w, "cannot create attribute"),
             Handle::Kind::Attribute);
    checkStatus(H5Awrite(a.id(), type, v), w, "cannot write attribute");
}
}  // namespace

void Group::setAttribute(const std::string& name, double value) const {
    writeAttribute(h_.id(), where() + "@" + name, name, &value, 1, H5T_NATIVE_DOUBLE);
}
void Group::setAttribute(const std::string& name, std::int64_t value) const {
    writeAttribute(h_.id(), where() + "@" + name, name, &value, 1, H5T_NATIVE_INT64);
}
void Group::setAttribute(const std::string& name, const std::vector<double>& value) const {
    // Always 1D (even of length 1) so the reader can tell it from a scalar.
    const std::string w = where() + "@" + name;
    const hsize_t dims[1] = {value.size()};
    Handle space(check(H5Screate_simple(1, dims, nullptr), w, "cannot create a dataspace"), Handle::Kind::Dataspace);
    if (H5Aexists(h_.id(), name.c_str()) > 0) H5Adelete(h_.id(), name.c_str());
    Handle a(check(H5Acreate2(h_.id(), name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT), w,
                   "cannot create attribute"),
             Handle::Kind::Attribute);
    if (!value.empty()) checkStatus(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, value.data()), w, "cannot write attribute");
}
void Group::setAttribute(const std::string& name, const std::string& value) const {
    const std::string w = where() + "@" + name;
    Handle type(check(H5Tcopy(H5T_C_S1), w, "cannot copy the string type"), Handle::Kind::Datatype);
    checkStatus(H5Tset_size(type.id(), std::max<std::size_t>(1, value.size())), w, "cannot size the string type");
    const std::string padded = value.empty() ? std::string(1, '\0') : value;
    writeAttribute(h_.id(), w, name, padded.data(), 1, type.id());
}

Handle Group::openAttribute(const std::string& name) const {
    const std::string w = where() + "@" + name;
    if (H5Aexists(h_.id(), name.c_str()) <= 0) throw Error(w + ": no such attribute");
    return {check(H5Aopen(h_.id(), name.c_str(), H5P_DEFAULT), w, "cannot open attribute"), Handle::Kind::Attribute};
}

bool Group::hasAttribute(const std::string& name) const { return H5Aexists(h_.id(), name.c_str()) > 0; }

double Group::doubleAttribute(const std::string& name) const {
    Handle a = openAttribute(name);
    double v = 0;
    checkStatus(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), where() + "@" + name, "cannot read attribute");
    return v;
}
std::int64_t Group::intAttribute(const std::string& name) const {
    Handle a = openAttribute(name);
    std::int64_t v = 0;
    checkStatus(H5Aread(a.id(), H5T_NATIVE_INT64, &v), where() + "@" + name, "cannot read attribute");
    return v;
}
std::vector<double> Group::doublesAttribute(const std::string& name) const {
    const std::string w = where() + "@" + name;
    Handle a = openAttribute(name);
    Handle space(check(H5Aget_space(a.id()), w, "cannot read the dataspace"), Handle::Kind::Dataspace);
    const hssize_t n = H5Sget_simple_extent_npoints(space.id());
    std::vector<double> v(std::size_t(std::max<hssize_t>(0, n)));
    if (!v.empty()) checkStatus(H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()), w, "cannot read attribute");
    return v;
}
std::string Group::stringAttribute(const std::string& name) const {
    const std::string w = where() + "@" + name;
    Handle a = openAttribute(name);
    Handle type(check(H5Aget_type(a.id()), w, "cannot read the attribute type"), Handle::Kind::Datatype);
    if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0)
        throw Error(w + ": expected a fixed-length string attribute");
    std::string v(H5Tget_size(type.id()), '\0');
    checkStatus(H5Aread(a.id(), type.id(), v.data()), w, "cannot read attribute");
    v.resize(std::strlen(v.c_str()));
    return v;
}

File::File(Handle h, std::string name)
    : name_(std::move(name)),
      root_(Handle(check(H5Gopen2(h.id(), "/", H5P_DEFAULT), name_, "cannot open the root group"), Handle::Kind::Group),
            name_, "/"),
      file_(std::move(h)) {}

File File::create(const std::filesystem::path& path) {
    silenceLibrary();
    const std::string name = path.string();
    const Handle fcpl = untimed(H5P_FILE_CREATE, name);  // the root group's header too
    Handle h(check(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.id(), H5P_DEFAULT), name, "cannot create the file"),
             Handle::Kind::File);
    return File(std::move(h), name);
}

File File::openReadOnly(const std::filesystem::path& path) {
    silenceLibrary();
    const std::string name = path.string();
    if (!std::filesystem::is_regular_file(path)) throw Error(name + ": file not found");
    Handle h(check(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), name, "cannot open as HDF5"), Handle::Kind::File);
    return File(std::move(h), name);
}

void File::close() {
    root_ = Group(Handle(), name_, "/");
    if (file_.id() >= 0) {
        // Flush first: with a group or dataset of the file still open H5Fclose only marks the
        // file for closing, and a write that fails later (a full disk) is never reported.
        if (H5Fflush(file_.id(), H5F_SCOPE_GLOBAL) < 0) {
            H5Fclose(file_.release());
            fail(name_, "cannot write the file (disk full?)");
        }
        const herr_t s = H5Fclose(file_.release());  // forgotten even if closing failed
        if (s < 0) fail(name_, "cannot close (flush) the file");
    }
}

}  // namespace sabo::solver::io::hdf5
