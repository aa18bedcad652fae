#include "crackSurface.H"
#include "fragments.H"
#include "fractureSummary.H"
#include "samplerOutput.H"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double norm(const V3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// the square facet of crackSurface.H on the spring from a to b
CrackFacet facetOf(const V3& a, const V3& b, double dp)
{
    CrackFacet f;
    const V3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    f.springLength = norm(d);
    for (int k = 0; k < 3; ++k)
    {
        f.normal[k] = d[k] / f.springLength;
        f.centre[k] = 0.5 * (a[k] + b[k]);
    }
    int least = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(f.normal[k]) < std::abs(f.normal[least])) least = k;
    V3 axis{0, 0, 0};
    axis[least] = 1;
    V3 u = cross(f.normal, axis);
    const double nu = norm(u);
    for (double& c : u) c /= nu;
    const V3 v = cross(f.normal, u);
    const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k) f.corners[c][k] = f.centre[k] + 0.5 * dp * (su[c] * u[k] + sv[c] * v[k]);
    return f;
}

std::string xmlNumber(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string xmlEscaped(const std::string& s)
{
    std::string out;
    for (char c : s)
    {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

// appended raw data of a .vtp: UInt64 byte count, then the values
class AppendedData
{
public:
    // the DataArray element of the next block
    template <class T>
    std::string add(const std::vector<T>& values, const char* type, const char* name, int components)
    {
        const std::uint64_t bytes = values.size() * sizeof(T);
        std::string e = std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
                        "\" NumberOfComponents=\"" + std::to_string(components) +
                        "\" format=\"appended\" offset=\"" + std::to_string(data_.size()) + "\"/>\n";
        append(&bytes, sizeof bytes);
        if (bytes) append(values.data(), std::size_t(bytes));
        return e;
    }
    const std::string& data() const { return data_; }

private:
    void append(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
    std::string data_;
};

bool littleEndian()
{
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
}
}

CrackSurfaceSettings readCrackSurfaceSettings(const Dictionary& d)
{
    d.checkKeywords({"facetSpringLength"});
    CrackSurfaceSettings s;
    s.facetSpringLength = d.getScalarOr("facetSpringLength", s.facetSpringLength);
    if (!(s.facetSpringLength >= 1) || !std::isfinite(s.facetSpringLength))
        d.fail("facetSpringLength", "facetSpringLength (in dp) must be >= 1: the nearest-neighbour springs, of "
                                    "length dp, give the facets");
    return s;
}

double caseParticleSpacing(const SampledState& state, const std::string& caseDir)
{
    if (state.meta.attributes.count("dp")) return numericAttribute(state, "dp");
    const Dictionary blocks = Dictionary::readFile((fs::path(caseDir) / "system" / "blockParticlesDict").string());
    return blocks.getPositive("dp", &dimLength);
}

CrackSurfaceTracker::CrackSurfaceTracker(const PseudoSpringNetwork& net, const CrackSurfaceSettings& settings,
                                         double dp, const MinimumImage& image)
    : net_(net), image_{{image.period[0], image.period[1], image.period[2]}}, dp_(dp),
      maxLength_(settings.facetSpringLength * dp),
      firstBroken_(net.springCount(), std::numeric_limits<double>::quiet_NaN())
{
    if (!(dp > 0)) throw FatalError("Bad particle spacing", "the crack surface needs dp > 0, got " + xmlNumber(dp));
}

CrackSurface CrackSurfaceTracker::surface(const SampledState& state)
{
    if (any_ && !(state.time > lastTime_))
        throw FatalError("States out of order", "the crack surface of " + state.path + " (time " +
                                                    xmlNumber(state.time) + ") follows a state at time " +
                                                    xmlNumber(lastTime_) + "; the states must be in time order",
                         SourceLocation{state.path});
    any_ = true;
    lastTime_ = state.time;
    const std::size_t slots = net_.particleCount();
    const std::vector<std::int64_t> at = particleOfSlot(state, slots, "the first analysed state");
    const FieldArray& mask = stateField(state, fieldName::brokenSpringMask);
    const FieldArray& X = stateField(state, fieldName::referencePosition, 3);
    const FieldArray& body = stateField(state, fieldName::body);
    const FieldArray* u = state.fields.find(fieldName::displacement);
    if (u) u = &stateField(state, fieldName::displacement, 3);
    auto broken = [&](std::size_t s, std::int32_t k) {
        return ((brokenSpringBits(mask, std::size_t(at[s])) >> k) & 1u) != 0;
    };
    auto point = [&](const FieldArray& f, std::size_t s) {
        const std::size_t i = std::size_t(at[s]);
        return V3{valueAsDouble(f, 0, i), valueAsDouble(f, 1, i), valueAsDouble(f, 2, i)};
    };

    CrackSurface out;
    out.time = state.time;
    out.timeName = state.timeName;
    out.side = dp_;
    out.hasDisplacement = u != nullptr;
    for (std::size_t s = 0; s < slots; ++s)
    {
        if (at[s] < 0) continue;
        const std::int32_t begin = net_.offsets[s];
        for (std::int32_t k = begin; k < net_.offsets[s + 1]; ++k)
        {
            const std::size_t t = std::size_t(net_.partner[std::size_t(k)]);
            if (t < s || at[t] < 0) continue;  // each spring once, from its lower slot
            const auto tBegin = net_.partner.begin() + net_.offsets[t];
            const auto back = std::lower_bound(tBegin, net_.partner.begin() + net_.offsets[t + 1], std::int32_t(s));
            if (!broken(s, k - begin) && !broken(t, std::int32_t(back - tBegin))) continue;
            // b: the partner's nearest periodic image, where the spring ran
            const V3 a = point(X, s), bt = point(X, t);
            const Vec3T<double> e = image_(Vec3T<double>(bt[0] - a[0], bt[1] - a[1], bt[2] - a[2]));
            const V3 d{e.x, e.y, e.z}, b = image_.any() ? V3{a[0] + e.x, a[1] + e.y, a[2] + e.z} : bt;
            if (norm(d) > maxLength_) continue;
            double& first = firstBroken_[std::size_t(k)];
            if (std::isnan(first)) first = state.time;
            CrackFacet f = facetOf(a, b, dp_);
            f.firstBrokenTime = first;
            f.body = int(valueAsDouble(body, 0, std::size_t(at[s])));
            if (u)
            {
                const V3 ua = point(*u, s), ub = point(*u, t);
                for (int c = 0; c < 3; ++c) f.displacement[c] = 0.5 * (ua[c] + ub[c]);
            }
            out.facets.push_back(f);
        }
    }
    return out;
}

void writeCrackSurfaceVtp(const std::string& path, const CrackSurface& s)
{
    const std::size_t n = s.facets.size();
    std::vector<double> points, displacement, firstBroken, length, normal;
    std::vector<std::int32_t> body;
    std::vector<std::int64_t> connectivity, offsets;
    for (std::size_t f = 0; f < n; ++f)
    {
        const CrackFacet& c = s.facets[f];
        for (int q = 0; q < 4; ++q)
        {
            points.insert(points.end(), c.corners[q].begin(), c.corners[q].end());
            displacement.insert(displacement.end(), c.displacement.begin(), c.displacement.end());
            connectivity.push_back(std::int64_t(4 * f + q));
        }
        offsets.push_back(std::int64_t(4 * f + 4));
        firstBroken.push_back(c.firstBrokenTime);
        length.push_back(c.springLength);
        normal.insert(normal.end(), c.normal.begin(), c.normal.end());
        body.push_back(c.body);
    }
    AppendedData data;
    std::ostringstream x;
    x << "<?xml version=\"1.0\"?>\n"
      << "<!-- crackSample: crack surface of " << xmlEscaped(s.timeName) << " (src/sampling/crackSurface.H): one "
      << "square facet of side dp per broken nearest-neighbour pseudo-spring, at the reference positions -->\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"" << (littleEndian() ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n<PolyData>\n<FieldData>\n"
      << "<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
      << xmlNumber(s.time) << "</DataArray>\n</FieldData>\n"
      << "<Piece NumberOfPoints=\"" << 4 * n << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      << "NumberOfPolys=\"" << n << "\">\n";
    x << "<Points>\n" << data.add(points, "Float64", "Points", 3) << "</Points>\n";
    if (s.hasDisplacement)
        x << "<PointData Vectors=\"displacement\">\n"
          << data.add(displacement, "Float64", "displacement", 3) << "</PointData>\n";
    x << "<CellData Scalars=\"firstBrokenTime\">\n"
      << data.add(firstBroken, "Float64", "firstBrokenTime", 1) << data.add(length, "Float64", "springLength", 1)
      << data.add(body, "Int32", "body", 1) << data.add(normal, "Float64", "normal", 3) << "</CellData>\n";
    x << "<Polys>\n"
      << data.add(connectivity, "Int64", "connectivity", 1) << data.add(offsets, "Int64", "offsets", 1)
      << "</Polys>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_" << data.data()
      << "\n</AppendedData>\n</VTKFile>\n";
    writeTextFile(path, x.str());
}

void writeCrackSurfacePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& files)
{
    std::ostringstream x;
    x << "<?xml version=\"1.0\"?>\n"
      << "<!-- crackSample: the crack surfaces of the sampled states (src/sampling/crackSurface.H) -->\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& [time, file] : files)
        x << "<DataSet timestep=\"" << xmlNumber(time) << "\" group=\"\" part=\"0\" file=\"" << xmlEscaped(file)
          << "\"/>\n";
    x << "</Collection>\n</VTKFile>\n";
    writeTextFile(path, x.str());
}
}
