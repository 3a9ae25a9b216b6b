// External forces of eq. 2.34 applied as a first-order explicit velocity update each DT.
#pragma once
#include "dpm/particles.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- What one kick gave the particles: work (sum of m a.v dt with the mid-point
//  velocity, exact for a constant acceleration) and momentum (sum of m a dt).
struct KickResult
{
    double work = 0;
    std::array<double, 3> impulse{};
};

//- A force acting on particles between collisions. kick() changes velocities by
//  the impulse of one step.
template<int D>
class ExternalForce
{
public:
    virtual ~ExternalForce() = default;
    virtual std::string name() const = 0;
    virtual KickResult kick(ParticleStore<D>& p, double dt) const = 0;
};

//- The same acceleration for every particle: gravity, or a constant body force.
template<int D>
class UniformAcceleration final : public ExternalForce<D>
{
public:
    UniformAcceleration(std::string name, const std::array<double, 3>& a) : name_(std::move(name))
    { for (int d = 0; d < D; ++d) a_[d] = a[d]; }
    std::string name() const override { return name_; }
    KickResult kick(ParticleStore<D>& p, double dt) const override;

private:
    std::string name_;
    std::array<double, D> a_{};
};

//- A per-particle acceleration set anew every step by a coupling (the drag or
//  the far-field pressure gradient of eq. 2.34).
template<int D>
class ParticleAcceleration final : public ExternalForce<D>
{
public:
    explicit ParticleAcceleration(std::string name) : name_(std::move(name)) {}
    std::string name() const override { return name_; }
    KickResult kick(ParticleStore<D>& p, double dt) const override;
    std::array<std::vector<double>, D> a;

private:
    std::string name_;
};

} // namespace dpm
