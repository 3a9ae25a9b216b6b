// Tournament tree for the next event (see eventQueue.hpp).
#include "dpm/eventQueue.hpp"
#include "dpm/dynamics.hpp"

namespace dpm {

void EventQueue::assign(const std::vector<double>& times)
{
    n_ = static_cast<int>(times.size());
    leaves_ = 1;
    while (leaves_ < n_) leaves_ *= 2;
    node_.assign(2*leaves_, Node{never, n_});
    for (int i = 0; i < n_; ++i) node_[leaves_ + i] = Node{times[i], i};
    for (int k = leaves_ - 1; k >= 1; --k)
        node_[k] = earlier(node_[2*k], node_[2*k + 1]) ? node_[2*k] : node_[2*k + 1];
}

void EventQueue::update(int i, double time)
{
    int k = leaves_ + i;
    node_[k].time = time;
    for (k /= 2; k >= 1; k /= 2)
    {
        const Node& a = node_[2*k];
        const Node& b = node_[2*k + 1];
        const Node& best = earlier(a, b) ? a : b;
        if (node_[k].index == best.index && node_[k].time == best.time) break;
        node_[k] = best;
    }
}

} // namespace dpm
