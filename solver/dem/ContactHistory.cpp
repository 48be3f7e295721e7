#include "solver/dem/ContactHistory.hpp"

namespace sabo::solver::dem {

void ContactHistory::reset(std::size_t n) {
    for (int b = 0; b < 2; ++b) {
        key_[b].assign(n * capacity_, 0);
        spring_[b].assign(n * capacity_, ContactSprings{});
        count_[b].assign(n, 0);
    }
}

void ContactHistory::addRows(std::size_t n) {
    for (int b = 0; b < 2; ++b) {
        key_[b].resize(n * capacity_, 0);
        spring_[b].resize(n * capacity_, ContactSprings{});
        count_[b].resize(n, 0);
    }
}

void ContactHistory::restore(const Rows& rows) {
    capacity_ = rows.capacity;
    reset(rows.count.size());
    count_[prev_] = rows.count;
    key_[prev_] = rows.key;
    spring_[prev_] = rows.spring;
}

void ContactHistory::grow() {
    const int old = capacity_;
    capacity_ *= 2;
    const std::size_t n = rows();
    for (int b = 0; b < 2; ++b) {
        std::vector<std::int64_t> key(n * capacity_, 0);
        std::vector<ContactSprings> spring(n * capacity_);
        for (std::size_t i = 0; i < n; ++i)
            for (int s = 0; s < count_[b][i]; ++s) {
                key[i * capacity_ + s] = key_[b][i * old + s];
                spring[i * capacity_ + s] = spring_[b][i * old + s];
            }
        key_[b].swap(key);
        spring_[b].swap(spring);
    }
}

}  // namespace sabo::solver::dem
