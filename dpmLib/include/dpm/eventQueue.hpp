// Fast global minimum of per-particle event times: a complete binary tournament tree.
#pragma once
#include <cstdint>
#include <vector>

namespace dpm {

//- Each particle owns exactly one pending event time. The tree keeps, in every
//  internal node, the earliest (time, particle) of its subtree, so top() is O(1)
//  and update() is O(log N) with no stale entries to skip (unlike a heap with
//  lazy deletion). Ties go to the lower particle index, so runs are reproducible.
//  Interface: assign (bulk, O(N)), update (one particle), top, topTime.
class EventQueue
{
public:
    void assign(const std::vector<double>& times);
    void update(int i, double time);
    int top() const { return node_[1].index; }
    double topTime() const { return node_[1].time; }
    double time(int i) const { return node_[leaves_ + i].time; }
    int size() const { return n_; }

private:
    struct Node { double time; int index; };
    static bool earlier(const Node& a, const Node& b)
    { return a.time < b.time || (a.time == b.time && a.index < b.index); }
    std::vector<Node> node_;
    int leaves_ = 1;
    int n_ = 0;
};

} // namespace dpm
