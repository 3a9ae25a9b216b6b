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
    const double old = node_[k].time;
    node_[k].time = time;
    if (time <= old)
    {
        // Earlier: i climbs while it beats the recorded winner (one load per level).
        for (k /= 2; k >= 1; k /= 2)
        {
            Node& n = node_[k];
            if (n.index != i && !earlier(Node{time, i}, n)) break;
            n = Node{time, i};
        }
    }
    else
    {
        // Later: replay the matches i had won; elsewhere nothing changes.
        for (k /= 2; k >= 1 && node_[k].index == i; k /= 2)
            node_[k] = earlier(node_[2*k], node_[2*k + 1]) ? node_[2*k] : node_[2*k + 1];
    }
}

} // namespace dpm
