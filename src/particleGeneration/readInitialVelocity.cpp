#include "readInitialVelocity.H"

namespace sph
{
namespace
{
int readAxis(const Dictionary& d, const std::string& key)
{
    const std::string w = d.getChoice(key, {"x", "y", "z"});
    return w == "x" ? 0 : (w == "y" ? 1 : 2);
}

InitialVelocity readUniform(const Dictionary& d)
{
    d.checkKeywords({"type", "value"});
    const std::array<double, 3> v = d.getVector("value", &dimVelocity);
    return uniformVelocity(Point(v[0], v[1], v[2]));
}

InitialVelocity readCantileverBendingMode(const Dictionary& d)
{
    d.checkKeywords({"type", "clampedEnd", "axis", "direction", "length", "tipVelocity", "kL"});
    CantileverBendingMode m;
    m.clampedEnd = d.getScalar("clampedEnd", &dimLength);
    m.axis = readAxis(d, "axis");
    m.direction = readAxis(d, "direction");
    if (m.direction == m.axis)
        d.fail("direction", "'direction' (the velocity component) must differ from 'axis' (along the length): "
                            "a bending mode moves across its axis");
    m.length = d.getPositive("length", &dimLength);
    m.tipVelocity = d.getScalar("tipVelocity", &dimVelocity);
    if (d.found("kL")) m.kL = d.getPositive("kL", &dimless);
    return cantileverBendingVelocity(m);
}
}

const std::map<std::string, InitialVelocityReader>& initialVelocityTypes()
{
    static const std::map<std::string, InitialVelocityReader> types = {
        {"uniform", &readUniform},
        {"cantileverBendingMode", &readCantileverBendingMode},
    };
    return types;
}

std::vector<std::string> initialVelocityTypeNames()
{
    std::vector<std::string> names;
    for (const auto& t : initialVelocityTypes()) names.push_back(t.first);
    return names;
}

InitialVelocity readInitialVelocity(const Dictionary& d)
{
    const std::string type = d.getChoice("type", initialVelocityTypeNames());
    InitialVelocity v = initialVelocityTypes().at(type)(d);
    v.where = d.where();
    return v;
}
}
