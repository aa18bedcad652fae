#include "dictionaryEval.H"
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sph
{
namespace
{
constexpr int maxDepth = 200;

class Evaluator
{
public:
    Evaluator(const std::string& text, const std::function<double(const std::string&)>& variable,
              const SourceLocation& where)
        : s_(text), variable_(variable), where_(where)
    {}

    double run()
    {
        const double v = expression(0);
        skipSpace();
        if (i_ < s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
        if (!std::isfinite(v)) fail("the result is not a finite number");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw FatalError("Bad #eval", "#eval{" + s_ + "}: " + what + " (at character " +
                                          std::to_string(i_ + 1) + ")", where_);
    }

    void skipSpace()
    {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }

    bool accept(char c)
    {
        skipSpace();
        if (i_ < s_.size() && s_[i_] == c) { ++i_; return true; }
        return false;
    }

    void expect(char c)
    {
        if (!accept(c)) fail(std::string("expected '") + c + "'");
    }

    void enter(int depth) const
    {
        if (depth > maxDepth) fail("expression nested too deeply");
    }

    double expression(int depth)
    {
        enter(depth);
        double v = term(depth + 1);
        for (;;)
        {
            if (accept('+')) v += term(depth + 1);
            else if (accept('-')) v -= term(depth + 1);
            else return v;
        }
    }

    double term(int depth)
    {
        enter(depth);
        double v = unary(depth + 1);
        for (;;)
        {
            if (accept('*')) v *= unary(depth + 1);
            else if (accept('/')) v /= unary(depth + 1);
            else return v;
        }
    }

    double unary(int depth)
    {
        enter(depth);
        if (accept('-')) return -unary(depth + 1);
        if (accept('+')) return unary(depth + 1);
        const double base = primary(depth + 1);
        if (accept('^')) return std::pow(base, unary(depth + 1));
        return base;
    }

    double primary(int depth)
    {
        enter(depth);
        skipSpace();
        if (i_ >= s_.size()) fail("unexpected end, expected a number, $variable or '('");
        const char c = s_[i_];
        if (c == '(')
        {
            ++i_;
            const double v = expression(depth + 1);
            expect(')');
            return v;
        }
        if (c == '$') return variable();
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return function(depth);
        fail("unexpected '" + std::string(1, c) + "', expected a number, $variable or '('");
    }

    double number()
    {
        const char* begin = s_.c_str() + i_;
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        if (end == begin || errno == ERANGE) fail("bad number");
        i_ += static_cast<std::size_t>(end - begin);
        return v;
    }

    double variable()
    {
        ++i_;
        std::string name;
        if (i_ < s_.size() && s_[i_] == '{')
        {
            const std::size_t close = s_.find('}', i_);
            if (close == std::string::npos) fail("unterminated '${'");
            name = s_.substr(i_ + 1, close - i_ - 1);
            i_ = close + 1;
        }
        else
        {
            // name characters; '/' only as a scope separator followed by a name or '..'
            while (i_ < s_.size())
            {
                const unsigned char c = static_cast<unsigned char>(s_[i_]);
                const bool scope = c == '/' && i_ + 1 < s_.size() &&
                                   (std::isalpha(static_cast<unsigned char>(s_[i_ + 1])) ||
                                    s_[i_ + 1] == '_' || s_[i_ + 1] == '.');
                if (std::isalnum(c) || c == '_' || c == ':' || c == '.' || scope) name += s_[i_++];
                else break;
            }
        }
        if (name.empty()) fail("'$' without a variable name");
        return variable_(name);
    }

    double function(int depth)
    {
        std::string name;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
            name += s_[i_++];
        if (name == "pi")
        {
            if (accept('(')) expect(')');
            return M_PI;
        }
        static const char* const one[] = {"sqrt", "exp", "log", "sin", "cos", "tan",
                                          "asin", "acos", "atan", "abs", "floor", "ceil"};
        static const char* const two[] = {"pow", "min", "max"};
        int args = 0;
        for (const char* f : one) if (name == f) args = 1;
        for (const char* f : two) if (name == f) args = 2;
        if (args == 0)
            fail("unknown function or name '" + name + "' (valid: abs acos asin atan ceil cos exp floor log "
                                                        "max min pi pow sin sqrt tan)");
        expect('(');
        const double a = expression(depth + 1);
        double b = 0;
        if (args == 2)
        {
            expect(',');
            b = expression(depth + 1);
        }
        expect(')');
        if (name == "sqrt") return std::sqrt(a);
        if (name == "exp") return std::exp(a);
        if (name == "log") return std::log(a);
        if (name == "sin") return std::sin(a);
        if (name == "cos") return std::cos(a);
        if (name == "tan") return std::tan(a);
        if (name == "asin") return std::asin(a);
        if (name == "acos") return std::acos(a);
        if (name == "atan") return std::atan(a);
        if (name == "abs") return std::fabs(a);
        if (name == "floor") return std::floor(a);
        if (name == "ceil") return std::ceil(a);
        if (name == "pow") return std::pow(a, b);
        if (name == "min") return std::fmin(a, b);
        return std::fmax(a, b);
    }

    const std::string& s_;
    const std::function<double(const std::string&)>& variable_;
    const SourceLocation& where_;
    std::size_t i_ = 0;
};
}

double evaluateExpression(const std::string& text,
                          const std::function<double(const std::string&)>& variable,
                          const SourceLocation& where)
{
    return Evaluator(text, variable, where).run();
}
}
