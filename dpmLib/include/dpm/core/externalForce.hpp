// External forces of eq. 2.34 applied as a first-order explicit velocity update each DT.
#pragma once
#include "dpm/core/particles.hpp"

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

//- What a force is to the energy and momentum budgets (eqs. 2.59-2.61): each role
//  at most once in a simulation.
enum class ForceRole
{
    gravity,                //- E_pot's change as the kicks apply it (eq. 2.59)
    externalAcceleration,   //- a constant body force: E_other
    drag,                   //- E_drag (eq. 2.60)
    pressureGradient        //- -Vp grad p: E_buoy (eq. 2.61)
};

//- The role's name in series headers and summary keys ("gravity", "drag", ...).
std::string roleName(ForceRole role);

//- A force acting on particles between collisions. kick() changes velocities by
//  the impulse of one step.
template<int D>
class ExternalForce
{
public:
    virtual ~ExternalForce() = default;
    virtual ForceRole role() const = 0;
    std::string name() const { return roleName(role()); }
    virtual KickResult kick(ParticleStore<D>& p, double dt) const = 0;
};

//- The same acceleration for every particle: gravity, or a constant body force.
template<int D>
class UniformAcceleration final : public ExternalForce<D>
{
public:
    UniformAcceleration(ForceRole role, const std::array<double, 3>& a) : role_(role)
    { for (int d = 0; d < D; ++d) a_[d] = a[d]; }
    ForceRole role() const override { return role_; }
    KickResult kick(ParticleStore<D>& p, double dt) const override;

private:
    ForceRole role_;
    std::array<double, D> a_{};
};

//- A per-particle acceleration set anew every step by a coupling (the drag or
//  the far-field pressure gradient of eq. 2.34).
template<int D>
class ParticleAcceleration final : public ExternalForce<D>
{
public:
    explicit ParticleAcceleration(ForceRole role) : role_(role) {}
    ForceRole role() const override { return role_; }
    KickResult kick(ParticleStore<D>& p, double dt) const override;
    std::array<std::vector<double>, D> a;

private:
    ForceRole role_;
};

} // namespace dpm
