// Fast global minimum of per-particle event times: block minima under a tournament tree.
#pragma once
#include <cstdint>
#include <vector>

namespace dpm {

//- Each particle owns exactly one pending event time. Particles are grouped in blocks of
//  `blockSize` consecutive indices; each block's earliest event is a leaf of a complete
//  binary tournament tree whose internal nodes hold the earliest (time, particle) of their
//  subtree (the thesis's per-cell minima, section 2.3, with a tree over the cells). top() is
//  O(1); update() touches one block (a contiguous scan only when the block's minimum got
//  later) and the short path of a tree that is N/blockSize leaves wide, so it stays in
//  cache. Ties go to the lower particle index, so runs are reproducible.
//  Interface: assign (bulk, O(N)), update (one particle), top, topTime, time.
class EventQueue
{
public:
    static constexpr int blockSize = 32;

    void assign(const std::vector<double>& times);
    void update(int i, double time);
    int top() const { return node_[1].index; }
    double topTime() const { return node_[1].time; }
    double time(int i) const { return time_[i]; }
    int size() const { return n_; }

private:
    struct Node { double time; int index; };
    static bool earlier(const Node& a, const Node& b)
    { return a.time < b.time || (a.time == b.time && a.index < b.index); }
    Node blockMinimum(int block) const;
    void setLeaf(int block, const Node& leaf);
    std::vector<double> time_;
    std::vector<Node> node_;
    int leaves_ = 1;
    int n_ = 0;
};

} // namespace dpm
