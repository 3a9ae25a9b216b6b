// Verlet neighbour lists with local updates: fixed-capacity per-particle lists over a cell grid.
#pragma once
#include "dpm/core/box.hpp"

#include <array>
#include <vector>

namespace dpm {

//- Each particle i owns a centre c_i (its position when its list was last made)
//  and stays within skin/2 of it. A pair is listed when |c_i - c_j| < R_i + R_j + skin,
//  so no unlisted pair can touch (section 2.3 with Donev-Torquato-Stillinger's
//  local updates). When one particle leaves its sphere only its own entries are
//  remade (relocate), in O(1), instead of every list. Lists hold at most
//  `capacity` neighbours (the thesis's neighbour-list size); more is an error.
//  Each list holds its lower indices (j < i) before its higher ones, so that every
//  pair can be visited once without a test per entry (beginUpper).
template<int D>
class NeighbourList
{
public:
    void init(const Box<D>& box, int n, int capacity, double maxRadius, double skin);
    //- Remake every list from centres c (any periodic image).
    void buildAll(const std::array<std::vector<double>, D>& c, const std::vector<double>& radius);
    //- Move particle i's centre to x and remake its entries (and its neighbours' entries of it).
    void relocate(int i, const std::array<double, D>& x, const std::vector<double>& radius);

    const int* begin(int i) const { return list_.data() + static_cast<std::size_t>(i)*capacity_; }
    const int* end(int i) const { return begin(i) + count_[i]; }
    //- The first of i's neighbours with a higher index (those up to end(i)).
    const int* beginUpper(int i) const { return begin(i) + lower_[i]; }
    std::size_t totalEntries() const { return total_; }
    int capacity() const { return capacity_; }

private:
    int cellIndex(const std::array<double, D>& x) const;
    void makeStencils();
    void insertInCell(int i, int cell);
    void removeFromCell(int i);
    template<class Visit> void forEachNear(int i, Visit&& visit) const;
    void findNeighbours(int i, const std::vector<double>& radius, std::vector<int>& out) const;
    void add(int i, int j);
    void remove(int i, int j);
    [[noreturn]] void overflow(int i) const;

    Box<D> box_;
    double skin_ = 0, cutoff_ = 0;             // cutoff_: 2 R_max + skin
    int capacity_ = 0;
    std::size_t total_ = 0;
    std::array<int, D> nCells_{};
    std::array<double, D> invCellSize_{};
    std::array<std::vector<double>, D> c_;          // centres, wrapped into the box
    std::vector<int> head_, next_, prev_, cellOf_;  // doubly linked cell lists
    //- Per direction and cell coordinate, the neighbouring coordinates (itself included, each
    //  once: fewer at closed walls and in narrow periodic boxes): a cell's stencil is their
    //  product. Tables of a few cells a direction, not one per cell, so they stay in L1.
    std::array<std::vector<std::array<int, 3>>, D> axisNeighbours_;
    std::array<std::vector<int>, D> axisCount_;
    std::vector<int> list_, count_, lower_;      // lower_: entries j < i, first in i's list
    std::vector<unsigned> mark_;                 // relocate: stamp_ near and new, stamp_ + 1 near and listed before
    unsigned stamp_ = 0;
};

//- Default list capacity: the most neighbours whose centres fit within the cutoff
//  at close packing, plus a margin.
int defaultNeighbourCapacity(int dimension, double minRadius, double maxRadius, double skin);

} // namespace dpm
