// Drag closures: the interface every law implements and the run-time selection table.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- What a drag law needs at one particle (SI units).
struct DragState
{
    double voidFraction = 1.0;   // eps, in (0, 1]
    double slip = 0.0;           // |u - v|, gas minus particle velocity, >= 0 (m/s)
    double diameter = 0.0;       // d_p > 0 (m)
    double gasDensity = 0.0;     // rho_g > 0 (kg/m^3)
    double gasViscosity = 0.0;   // mu_g > 0 (Pa s)
};

//- A drag closure. Every law gives the inter-phase momentum exchange coefficient
//  beta of eq. 2.34, so that the drag force on one particle is
//      F = Vp beta/(1 - eps) (u - v),   Vp = pi d^3/6,
//  and the force per unit volume on the gas is -beta (u - v). The particle feels the
//  far-field pressure gradient separately (-Vp grad p in eq. 2.34); the laws are
//  written for that split, which is why a correlation for the *total* fluid force
//  (Table 4.1's f(eps)) enters with an extra factor eps (eq. 4.2).
//
//  Laws implement betaOverSolidsFraction() = beta/(1 - eps), which stays finite at
//  eps = 1 (a single particle); beta() and forceCoefficient() are built on it.
class DragLaw
{
public:
    virtual ~DragLaw() = default;

    //- The name the law is selected by (its entry in dragLawTable()).
    virtual std::string name() const = 0;

    //- beta/(1 - eps) (kg/(m^3 s)) without checking the state: for loops over
    //  states that were checked already (or come from checked fields).
    virtual double betaOverSolidsFraction(const DragState& s) const = 0;

    //- beta of eq. 2.34 (kg/(m^3 s)); a dpm::Error names the law and the bad value
    //  if the state is out of range.
    double beta(const DragState& s) const;

    //- Vp beta/(1 - eps) (kg/s): the drag force on one particle is this times (u - v).
    //  Checked like beta(); at eps = 1 it is the single-particle drag coefficient.
    double forceCoefficient(const DragState& s) const;
};

//- Coefficients of one law by keyword, as read from its <name>Coeffs dictionary.
//  Each law knows its keywords; an unknown one is an error that lists the valid ones.
using DragCoefficients = std::map<std::string, double>;

//- One row of the run-time selection table.
struct DragLawEntry
{
    const char* name;       // keyword that selects the law
    const char* summary;    // formula family and source, one line
    std::unique_ptr<DragLaw> (*create)(const DragCoefficients&);
};

//- Every drag law, in a fixed order (the explicit table in src/drag/dragLaw.cpp).
const std::vector<DragLawEntry>& dragLawTable();

//- The names of dragLawTable(), in its order.
std::vector<std::string> dragLawNames();

//- The law called `name` built from `coeffs`. An unknown name is a dpm::Error that
//  lists the valid names; unknown or out-of-range coefficients are errors too.
std::unique_ptr<DragLaw> makeDragLaw(const std::string& name, const DragCoefficients& coeffs = {});

//- For the laws' create(): dpm::Error unless every keyword of `coeffs` is in `valid`.
void checkCoefficientNames(const std::string& law, const DragCoefficients& coeffs,
                           const std::vector<std::string>& valid);

//- coeffs[key] if given, otherwise `fallback`.
double coefficientOr(const DragCoefficients& coeffs, const std::string& key, double fallback);

} // namespace dpm
