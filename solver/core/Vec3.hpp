#pragma once
// Vector and symmetric-tensor types shared by every solver term.
// Vectors are Eigen 3-vectors (unaligned, so std::vector<Vec3> needs no allocator).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace sabo::solver {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Plain 3-vector for the pair loops that are vectorised across neighbours (Solver.cpp):
// GCC cannot vectorise a loop over Eigen 3-vectors (Eigen's partial 2-wide packets), but
// vectorises plain doubles 8 neighbours at a time.
struct Xyz {
    double x, y, z;
    double dot(const Xyz& o) const { return x * o.x + y * o.y + z * o.z; }
};

// Symmetric 3x3 tensor stored as 6 components (Voigt order xx, yy, zz, xy, xz, yz).
struct Sym3 {
    double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;

    static Sym3 fromMatrix(const Mat3& m) {
        return {m(0, 0), m(1, 1), m(2, 2), 0.5 * (m(0, 1) + m(1, 0)), 0.5 * (m(0, 2) + m(2, 0)),
                0.5 * (m(1, 2) + m(2, 1))};
    }
    Mat3 matrix() const {
        Mat3 m;
        m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
        return m;
    }
    double trace() const { return xx + yy + zz; }
    // Double contraction s:s.
    double ddot() const { return xx * xx + yy * yy + zz * zz + 2.0 * (xy * xy + xz * xz + yz * yz); }
    Sym3 deviator() const {
        const double t = trace() / 3.0;
        return {xx - t, yy - t, zz - t, xy, xz, yz};
    }
    Sym3 operator*(double f) const { return {xx * f, yy * f, zz * f, xy * f, xz * f, yz * f}; }
    Sym3 operator+(const Sym3& o) const {
        return {xx + o.xx, yy + o.yy, zz + o.zz, xy + o.xy, xz + o.xz, yz + o.yz};
    }
    Vec3 operator*(const Vec3& v) const {
        return {xx * v.x() + xy * v.y() + xz * v.z(), xy * v.x() + yy * v.y() + yz * v.z(),
                xz * v.x() + yz * v.y() + zz * v.z()};
    }
    Xyz operator*(const Xyz& v) const {
        return {xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z};
    }
};

}  // namespace sabo::solver
