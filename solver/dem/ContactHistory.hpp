#pragma once
// Contact springs (tangential and rolling, GrainContact.hpp) that outlive a step, stored per grain row and keyed by the partner's
// stable id (grain id >= 0, or wallKey(part) < 0 for a surface part), never by index, so
// neighbour-list rebuilds do not reset them. Each grain keeps its own copy of a pair's
// spring (the partner stores the mirror image), which lets the pair loop be gather-style:
// row i is read and written only by the thread that handles grain i.
// Double-buffered: a force pass reads last step's springs (previous) and writes the springs
// of the contacts it found (current); commit() makes current the previous. A contact that
// opens drops its spring (Cundall & Strack). Rows have a fixed capacity that grows on demand.
#include <cstdint>
#include <vector>

#include "solver/dem/GrainContact.hpp"

namespace sabo::solver::dem {

constexpr std::int64_t wallKey(int globalPart) { return -1 - std::int64_t(globalPart); }

class ContactHistory {
public:
    explicit ContactHistory(int capacity = 16) : capacity_(capacity) {}

    // Rows for n grains, all empty.
    void reset(std::size_t n);
    // Grows to n rows (n >= rows()), keeping the existing ones; new rows are empty.
    void addRows(std::size_t n);
    std::size_t rows() const { return count_[0].size(); }
    int capacity() const { return capacity_; }

    // Springs of (i, partner) from the previous pass, zero if the contact is new.
    ContactSprings previous(std::size_t i, std::int64_t partner) const {
        const std::size_t base = i * capacity_;
        for (int s = 0; s < count_[prev_][i]; ++s)
            if (key_[prev_][base + s] == partner) return spring_[prev_][base + s];
        return {};
    }
    // Starts row i of the current pass.
    void beginRow(std::size_t i) { count_[1 - prev_][i] = 0; }
    // Records a spring; false if row i is full (the pass must be redone after grow()).
    bool record(std::size_t i, std::int64_t partner, const ContactSprings& spring) {
        const int cur = 1 - prev_;
        if (count_[cur][i] >= capacity_) return false;
        const std::size_t slot = i * capacity_ + count_[cur][i]++;
        key_[cur][slot] = partner;
        spring_[cur][slot] = spring;
        return true;
    }
    void commit() { prev_ = 1 - prev_; }
    // Doubles the row capacity, keeping the previous pass.
    void grow();
    // Keeps rows keep[0] < keep[1] < ... of the previous pass as rows 0, 1, ... (grains that
    // left the run, DemStepper::removeOutside). Springs keyed by a removed partner stay until
    // the next pass drops them (that contact is not found again). No allocation.
    void select(const std::vector<std::uint32_t>& keep);

    // Number of stored springs of row i from the last committed pass.
    int count(std::size_t i) const { return count_[prev_][i]; }

    // The committed pass, for checkpoints: row i holds count[i] (key, spring) pairs at
    // slots i * capacity ..., the unused slots zero (the arrays keep what earlier passes
    // left there, which a resumed run does not have: zeroed, the checkpoints of a resumed
    // and an uninterrupted run are the same bytes).
    struct Rows {
        int capacity = 16;
        std::vector<int> count;
        std::vector<std::int64_t> key;
        std::vector<ContactSprings> spring;
    };
    Rows committed() const;
    // Replaces the history by `rows` as the previous pass (the current one is scratch).
    void restore(const Rows& rows);

private:
    int capacity_;
    int prev_ = 0;
    std::vector<std::int64_t> key_[2];
    std::vector<ContactSprings> spring_[2];
    std::vector<int> count_[2];
};

}  // namespace sabo::solver::dem
