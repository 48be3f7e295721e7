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

ContactHistory::Rows ContactHistory::committed() const {
    Rows r{capacity_, count_[prev_], key_[prev_], spring_[prev_]};
    const std::size_t cap = std::size_t(capacity_);
    for (std::size_t i = 0; i < r.count.size(); ++i)
        for (std::size_t s = std::size_t(r.count[i]); s < cap; ++s) {
            r.key[i * cap + s] = 0;
            r.spring[i * cap + s] = ContactSprings{};
        }
    return r;
}

void ContactHistory::restore(const Rows& rows) {
    capacity_ = rows.capacity;
    reset(rows.count.size());
    count_[prev_] = rows.count;
    key_[prev_] = rows.key;
    spring_[prev_] = rows.spring;
}

void ContactHistory::select(const std::vector<std::uint32_t>& keep) {
    const std::size_t n = keep.size(), cap = std::size_t(capacity_);
    for (std::size_t k = 0; k < n; ++k) {  // keep[k] >= k: in place
        const std::size_t from = keep[k];
        count_[prev_][k] = count_[prev_][from];
        for (int s = 0; s < count_[prev_][k]; ++s) {
            key_[prev_][k * cap + s] = key_[prev_][from * cap + s];
            spring_[prev_][k * cap + s] = spring_[prev_][from * cap + s];
        }
    }
    for (int b = 0; b < 2; ++b) {
        key_[b].resize(n * cap);
        spring_[b].resize(n * cap);
        count_[b].resize(n);
    }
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
