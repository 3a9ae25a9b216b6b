// What particleModel auto chose: the summary's keys and the log's line.
#include "dpm/diagnostics/choiceSummary.hpp"

#include <sstream>

namespace dpm {

void addChoiceSummary(Summary& s, const ModelChoice* c)
{
    if (!c) return;
    s.add("autoScene", c->scene);
    s.add("autoWhy", c->why);
    s.add("autoChoice", c->row.choice);
    s.add("autoAccuracy", c->accuracy);
    s.add("autoRequiredAccuracy", c->row.requiredAccuracy);
    s.add("autoMeasuredCost", c->row.cost);
    s.add("autoMeasured", static_cast<long long>(c->measured ? 1 : 0));
}

std::string describeChoice(const ModelChoice& c)
{
    std::ostringstream os;
    os << "particleModel auto: " << c.row.choice << ", for the nearest measured scene " << c.scene << ": " << c.why;
    if (c.measured)
        os << "; measured there " << c.row.cost << " CPU s per simulated s, error within " << c.row.requiredAccuracy
           << " of the exact model (accuracy " << c.accuracy << ", autoCoeffs; studies/speedAccuracy/modelChoices.csv)";
    else
        os << "; no measured choice of that scene is within accuracy " << c.accuracy << ": the exact model";
    return os.str();
}

} // namespace dpm
