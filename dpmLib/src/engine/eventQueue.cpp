// Block minima under a tournament tree for the next event (see eventQueue.hpp).
#include "dpm/engine/eventQueue.hpp"
#include "dpm/engine/dynamics.hpp"

#include <algorithm>

namespace dpm {

EventQueue::Node EventQueue::blockMinimum(int block) const
{
    const int first = block*blockSize, last = std::min(n_, first + blockSize);
    Node best{never, first};
    for (int i = first; i < last; ++i)
        if (time_[i] < best.time) best = Node{time_[i], i};
    return best;
}

void EventQueue::assign(const std::vector<double>& times)
{
    n_ = static_cast<int>(times.size());
    time_ = times;
    const int blocks = std::max(1, (n_ + blockSize - 1)/blockSize);
    leaves_ = 1;
    while (leaves_ < blocks) leaves_ *= 2;
    node_.assign(2*leaves_, Node{never, n_});
    for (int b = 0; b < blocks; ++b) node_[leaves_ + b] = blockMinimum(b);
    for (int k = leaves_ - 1; k >= 1; --k)
        node_[k] = earlier(node_[2*k], node_[2*k + 1]) ? node_[2*k] : node_[2*k + 1];
}

void EventQueue::setLeaf(int block, const Node& leaf)
{
    int k = leaves_ + block;
    const Node old = node_[k];
    node_[k] = leaf;
    if (earlier(leaf, old) || (leaf.index == old.index && leaf.time == old.time))
    {
        // Earlier: the leaf climbs while it beats the recorded winner.
        const int from = old.index;
        for (k /= 2; k >= 1; k /= 2)
        {
            Node& n = node_[k];
            if (n.index != from && n.index != leaf.index && !earlier(leaf, n)) break;
            if (n.index != from && n.index != leaf.index) { n = leaf; continue; }
            n = earlier(node_[2*k], node_[2*k + 1]) ? node_[2*k] : node_[2*k + 1];
        }
    }
    else
    {
        // Later: replay the matches the old leaf had won; elsewhere nothing changes.
        for (k /= 2; k >= 1 && node_[k].index == old.index; k /= 2)
            node_[k] = earlier(node_[2*k], node_[2*k + 1]) ? node_[2*k] : node_[2*k + 1];
    }
}

void EventQueue::update(int i, double time)
{
    const double old = time_[i];
    time_[i] = time;
    const int b = i/blockSize;
    const Node& leaf = node_[leaves_ + b];
    if (earlier(Node{time, i}, leaf)) setLeaf(b, Node{time, i});
    else if (leaf.index == i && time != old) setLeaf(b, blockMinimum(b));
}

} // namespace dpm
