#include "dictionary/ExpressionEvaluator.H"

#include "errors/FatalError.H"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace scour
{

namespace
{
constexpr double pi = 3.14159265358979323846;

class Parser
{
public:
    Parser(const std::string& text, const std::string& file, int line)
        : text_(text), file_(file), line_(line)
    {
    }

    double run()
    {
        const double v = expr();
        skip();
        if (at_ < text_.size())
        {
            fail(std::string("unexpected '") + text_[at_] + "'");
        }
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw FatalIOError("#eval: " + what + " in expression \"" + text_ + "\"", file_, line_);
    }

    void skip()
    {
        while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])))
        {
            ++at_;
        }
    }

    bool accept(char c)
    {
        skip();
        if (at_ < text_.size() && text_[at_] == c)
        {
            ++at_;
            return true;
        }
        return false;
    }

    void enter()
    {
        // Bound the recursion so that hostile input cannot exhaust the stack.
        if (++depth_ > 200)
        {
            fail("expression nested too deeply");
        }
    }

    double expr()
    {
        enter();
        double v = term();
        for (;;)
        {
            if (accept('+'))
            {
                v += term();
            }
            else if (accept('-'))
            {
                v -= term();
            }
            else
            {
                break;
            }
        }
        --depth_;
        return v;
    }

    double term()
    {
        double v = unary();
        for (;;)
        {
            if (accept('*'))
            {
                v *= unary();
            }
            else if (accept('/'))
            {
                v /= unary();
            }
            else if (accept('%'))
            {
                v = std::fmod(v, unary());
            }
            else
            {
                break;
            }
        }
        return v;
    }

    double unary()
    {
        enter();
        double v = 0;
        if (accept('-'))
        {
            v = -unary();
        }
        else if (accept('+'))
        {
            v = unary();
        }
        else
        {
            v = power();
        }
        --depth_;
        return v;
    }

    double power()
    {
        const double base = primary();
        if (accept('^'))
        {
            return std::pow(base, unary());
        }
        return base;
    }

    std::vector<double> arguments()
    {
        std::vector<double> args;
        if (!accept('('))
        {
            fail("expected '(' after a function name");
        }
        if (accept(')'))
        {
            return args;
        }
        do
        {
            args.push_back(expr());
        } while (accept(','));
        if (!accept(')'))
        {
            fail("expected ')' closing the function arguments");
        }
        return args;
    }

    double call(const std::string& name)
    {
        skip();
        const bool hasArgs = at_ < text_.size() && text_[at_] == '(';
        if (!hasArgs)
        {
            if (name == "pi")
            {
                return pi;
            }
            if (name == "e")
            {
                return std::exp(1.0);
            }
            fail("unknown name '" + name + "'");
        }
        const std::vector<double> a = arguments();
        auto need = [&](std::size_t n)
        {
            if (a.size() != n)
            {
                fail("function " + name + " takes " + std::to_string(n) + " argument(s), got " +
                     std::to_string(a.size()));
            }
        };
        struct Unary
        {
            const char* name;
            double (*f)(double);
        };
        static const Unary unaries[] = {
            {"sqrt", [](double x) { return std::sqrt(x); }},
            {"sin", [](double x) { return std::sin(x); }},
            {"cos", [](double x) { return std::cos(x); }},
            {"tan", [](double x) { return std::tan(x); }},
            {"asin", [](double x) { return std::asin(x); }},
            {"acos", [](double x) { return std::acos(x); }},
            {"atan", [](double x) { return std::atan(x); }},
            {"sinh", [](double x) { return std::sinh(x); }},
            {"cosh", [](double x) { return std::cosh(x); }},
            {"tanh", [](double x) { return std::tanh(x); }},
            {"exp", [](double x) { return std::exp(x); }},
            {"log", [](double x) { return std::log(x); }},
            {"log10", [](double x) { return std::log10(x); }},
            {"mag", [](double x) { return std::fabs(x); }},
            {"abs", [](double x) { return std::fabs(x); }},
            {"floor", [](double x) { return std::floor(x); }},
            {"ceil", [](double x) { return std::ceil(x); }},
            {"round", [](double x) { return std::round(x); }},
            {"sign", [](double x) { return x >= 0 ? 1.0 : -1.0; }},
            {"degToRad", [](double x) { return x * pi / 180.0; }},
            {"radToDeg", [](double x) { return x * 180.0 / pi; }},
        };
        for (const Unary& u : unaries)
        {
            if (name == u.name)
            {
                need(1);
                return u.f(a[0]);
            }
        }
        if (name == "pi")
        {
            need(0);
            return pi;
        }
        if (name == "pow")
        {
            need(2);
            return std::pow(a[0], a[1]);
        }
        if (name == "atan2")
        {
            need(2);
            return std::atan2(a[0], a[1]);
        }
        if (name == "min" || name == "max")
        {
            if (a.empty())
            {
                fail("function " + name + " needs at least one argument");
            }
            double v = a[0];
            for (const double x : a)
            {
                v = name == "min" ? std::fmin(v, x) : std::fmax(v, x);
            }
            return v;
        }
        fail("unknown function '" + name + "'");
    }

    double primary()
    {
        skip();
        if (at_ >= text_.size())
        {
            fail("unexpected end of expression");
        }
        const char c = text_[at_];
        if (c == '(')
        {
            ++at_;
            const double v = expr();
            if (!accept(')'))
            {
                fail("missing ')'");
            }
            return v;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
        {
            const char* begin = text_.c_str() + at_;
            char* end = nullptr;
            const double v = std::strtod(begin, &end);
            if (end == begin)
            {
                fail("bad number");
            }
            at_ += static_cast<std::size_t>(end - begin);
            return v;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
        {
            std::string name;
            while (at_ < text_.size() &&
                   (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'))
            {
                name += text_[at_++];
            }
            return call(name);
        }
        fail(std::string("unexpected '") + c + "'");
    }

    const std::string& text_;
    const std::string& file_;
    int line_;
    std::size_t at_ = 0;
    int depth_ = 0;
};
} // namespace

double evaluateExpression(const std::string& expression, const std::string& file, int line)
{
    return Parser(expression, file, line).run();
}

} // namespace scour
