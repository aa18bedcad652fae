#include "stateMetrics.H"
#include "sphCore/fatalError.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleKind.H"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace sph::regression
{
namespace
{
struct FluidView
{
    std::size_t n;
    const real* x;
    const real* v;
    const real* p;
    const std::int8_t* kind;
    explicit FluidView(const ParticleFields& s)
        : n(s.count()), x(s.get<real>(fieldName::position)), v(s.get<real>(fieldName::velocity)),
          p(s.get<real>(fieldName::pressure)), kind(s.get<std::int8_t>(fieldName::kind))
    {}
    bool fluid(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::fluid); }
    double pos(std::size_t i, int k) const { return double(x[std::size_t(k) * n + i]); }
    double speed(std::size_t i) const
    {
        const double a = v[i], b = v[n + i], c = v[2 * n + i];
        return std::sqrt(a * a + b * b + c * c);
    }
};
}

TankMetrics measureTank(const ParticleFields& state, const TankGeometry& tank)
{
    const FluidView f(state);
    TankMetrics m;
    double sum = 0;
    std::size_t bottom = 0;
    std::map<std::pair<long, long>, double> top;
    for (std::size_t i = 0; i < f.n; ++i)
    {
        if (!f.fluid(i)) continue;
        ++m.fluidParticles;
        const double x = f.pos(i, 0), y = f.pos(i, 1), z = f.pos(i, 2);
        if (!(x >= 0 && x <= tank.length && y >= 0 && y <= tank.width && z >= 0)) ++m.fluidOutsideTank;
        m.maxSpeed = std::max(m.maxSpeed, f.speed(i));
        if (z < tank.dp)
        {
            sum += double(f.p[i]) + tank.rho0 * tank.g * z;
            ++bottom;
        }
        const auto column = std::make_pair(long(std::floor(x / tank.dp)), long(std::floor(y / tank.dp)));
        auto it = top.find(column);
        if (it == top.end()) top.emplace(column, z);
        else it->second = std::max(it->second, z);
    }
    if (bottom == 0 || top.empty()) return m;
    m.bottomPressure = sum / double(bottom);
    for (std::size_t i = 0; i < f.n; ++i)
    {
        if (!f.fluid(i) || !(f.pos(i, 2) < tank.dp)) continue;
        const double head = double(f.p[i]) + tank.rho0 * tank.g * f.pos(i, 2);
        m.bottomPressureSpread = std::max(m.bottomPressureSpread, std::abs(head - m.bottomPressure));
    }
    m.surfaceMin = m.surfaceMax = top.begin()->second;
    double surface = 0;
    for (const auto& c : top)
    {
        m.surfaceMin = std::min(m.surfaceMin, c.second);
        m.surfaceMax = std::max(m.surfaceMax, c.second);
        surface += c.second;
    }
    m.meanSurface = surface / double(top.size());
    return m;
}

double surgeFront(const ParticleFields& state, double quantile)
{
    const FluidView f(state);
    std::vector<double> xs;
    for (std::size_t i = 0; i < f.n; ++i)
        if (f.fluid(i)) xs.push_back(f.pos(i, 0));
    if (xs.empty()) throw FatalError("No fluid", "the state has no fluid particle to find a surge front in");
    const std::size_t k = std::min(xs.size() - 1, std::size_t(std::ceil(quantile * double(xs.size()))) - 1);
    std::nth_element(xs.begin(), xs.begin() + long(k), xs.end());
    return xs[k];
}

std::vector<SurgePoint> readMartinMoyce(const std::string& csvPath)
{
    std::ifstream in(csvPath);
    if (!in) throw FatalError("Cannot read", "cannot open the Martin & Moyce table '" + csvPath + "'");
    std::vector<SurgePoint> table;
    std::string line;
    bool header = true;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        if (header) { header = false; continue; }  // Z,T,T_lethe
        std::istringstream row(line);
        std::string z, t;
        std::getline(row, z, ',');
        std::getline(row, t, ',');
        table.push_back({std::stod(t), std::stod(z)});
    }
    if (table.size() < 2) throw FatalError("Cannot read", "'" + csvPath + "' holds fewer than 2 rows");
    return table;
}

double martinMoyceFront(const std::vector<SurgePoint>& table, double T)
{
    for (std::size_t k = 1; k < table.size(); ++k)
        if (T <= table[k].T)
        {
            const SurgePoint& a = table[k - 1];
            const SurgePoint& b = table[k];
            return a.Z + (b.Z - a.Z) * (T - a.T) / (b.T - a.T);
        }
    throw FatalError("Out of range", "T = " + std::to_string(T) + " is beyond the Martin & Moyce table");
}
}
