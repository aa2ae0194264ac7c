// SPDX-License-Identifier: MIT
// CountedReal: a double that counts the arithmetic done with it, for the benchmark's count of
// floating-point operations (docs/performance.md, "Counting the multiply-adds"). It is Real only
// in the counting build (math/real.hpp, ROBOMECH_COUNTING_BUILD), never in the library: the
// counters below are global state, which the normal core does not have.
//   counted: binary +, -, *, / and their compound forms, between two CountedReals or a
//            CountedReal and a double (additions and subtractions together), and each call of
//            sqrt, sin, cos, atan2 and the other functions below
//   not counted: unary minus, comparisons, copies, abs (a sign bit, not arithmetic)
// Conversion from double is implicit (a constant of the code joins a counted expression); to
// double it is explicit, so that the compiler shows every place where a count would be lost.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace robomech {

struct OperationCounts {
    long long multiplications = 0;
    long long additions = 0;  // and subtractions
    long long divisions = 0;
    long long calls = 0;  // sqrt and the transcendental functions
};

inline OperationCounts operator-(const OperationCounts& after, const OperationCounts& before) {
    return {after.multiplications - before.multiplications, after.additions - before.additions,
            after.divisions - before.divisions, after.calls - before.calls};
}

// Every CountedReal operation of the program adds to these (single-threaded use only).
inline OperationCounts counted_operations;

class CountedReal {
public:
    constexpr CountedReal() = default;
    constexpr CountedReal(double value) : value_(value) {}  // NOLINT: implicit on purpose
    constexpr explicit operator double() const { return value_; }
    constexpr double value() const { return value_; }

    CountedReal& operator+=(const CountedReal& x) {
        ++counted_operations.additions;
        value_ += x.value_;
        return *this;
    }
    CountedReal& operator-=(const CountedReal& x) {
        ++counted_operations.additions;
        value_ -= x.value_;
        return *this;
    }
    CountedReal& operator*=(const CountedReal& x) {
        ++counted_operations.multiplications;
        value_ *= x.value_;
        return *this;
    }
    CountedReal& operator/=(const CountedReal& x) {
        ++counted_operations.divisions;
        value_ /= x.value_;
        return *this;
    }
    friend CountedReal operator+(CountedReal x, const CountedReal& y) { return x += y; }
    friend CountedReal operator-(CountedReal x, const CountedReal& y) { return x -= y; }
    friend CountedReal operator*(CountedReal x, const CountedReal& y) { return x *= y; }
    friend CountedReal operator/(CountedReal x, const CountedReal& y) { return x /= y; }
    friend constexpr CountedReal operator-(const CountedReal& x) { return -x.value_; }
    friend constexpr CountedReal operator+(const CountedReal& x) { return x; }

    friend constexpr bool operator==(const CountedReal& x, const CountedReal& y) {
        return x.value_ == y.value_;
    }
    friend constexpr bool operator!=(const CountedReal& x, const CountedReal& y) {
        return x.value_ != y.value_;
    }
    friend constexpr bool operator<(const CountedReal& x, const CountedReal& y) {
        return x.value_ < y.value_;
    }
    friend constexpr bool operator<=(const CountedReal& x, const CountedReal& y) {
        return x.value_ <= y.value_;
    }
    friend constexpr bool operator>(const CountedReal& x, const CountedReal& y) {
        return x.value_ > y.value_;
    }
    friend constexpr bool operator>=(const CountedReal& x, const CountedReal& y) {
        return x.value_ >= y.value_;
    }

private:
    double value_ = 0.0;
};

// The functions Eigen and the core call on a Real, found by argument-dependent lookup.
inline CountedReal counted_call(double value) {
    ++counted_operations.calls;
    return value;
}
inline CountedReal sqrt(const CountedReal& x) { return counted_call(std::sqrt(x.value())); }
inline CountedReal sin(const CountedReal& x) { return counted_call(std::sin(x.value())); }
inline CountedReal cos(const CountedReal& x) { return counted_call(std::cos(x.value())); }
inline CountedReal tan(const CountedReal& x) { return counted_call(std::tan(x.value())); }
inline CountedReal asin(const CountedReal& x) { return counted_call(std::asin(x.value())); }
inline CountedReal acos(const CountedReal& x) { return counted_call(std::acos(x.value())); }
inline CountedReal atan(const CountedReal& x) { return counted_call(std::atan(x.value())); }
inline CountedReal exp(const CountedReal& x) { return counted_call(std::exp(x.value())); }
inline CountedReal log(const CountedReal& x) { return counted_call(std::log(x.value())); }
inline CountedReal atan2(const CountedReal& y, const CountedReal& x) {
    return counted_call(std::atan2(y.value(), x.value()));
}
inline CountedReal hypot(const CountedReal& x, const CountedReal& y) {
    return counted_call(std::hypot(x.value(), y.value()));
}
inline CountedReal remainder(const CountedReal& x, const CountedReal& y) {
    return counted_call(std::remainder(x.value(), y.value()));
}
inline CountedReal pow(const CountedReal& x, const CountedReal& y) {
    return counted_call(std::pow(x.value(), y.value()));
}
inline CountedReal abs(const CountedReal& x) { return std::abs(x.value()); }
inline CountedReal fabs(const CountedReal& x) { return std::abs(x.value()); }
inline CountedReal floor(const CountedReal& x) { return std::floor(x.value()); }
inline CountedReal ceil(const CountedReal& x) { return std::ceil(x.value()); }
inline bool isfinite(const CountedReal& x) { return std::isfinite(x.value()); }
inline bool isnan(const CountedReal& x) { return std::isnan(x.value()); }
inline bool isinf(const CountedReal& x) { return std::isinf(x.value()); }

}  // namespace robomech

namespace Eigen {

template <>
struct NumTraits<robomech::CountedReal> : NumTraits<double> {
    using Real = robomech::CountedReal;
    using NonInteger = robomech::CountedReal;
    using Nested = robomech::CountedReal;
    using Literal = robomech::CountedReal;
    enum {
        IsComplex = 0,
        IsInteger = 0,
        IsSigned = 1,
        RequireInitialization = 1,
        ReadCost = 1,
        AddCost = 1,
        MulCost = 1
    };
    static Real epsilon() { return NumTraits<double>::epsilon(); }
    static Real dummy_precision() { return NumTraits<double>::dummy_precision(); }
    static Real highest() { return NumTraits<double>::highest(); }
    static Real lowest() { return NumTraits<double>::lowest(); }
    static Real infinity() { return NumTraits<double>::infinity(); }
    static Real quiet_NaN() { return NumTraits<double>::quiet_NaN(); }
};

}  // namespace Eigen

namespace std {

// std::numeric_limits<Real>::infinity() and the like in the core mean the double's.
template <>
class numeric_limits<robomech::CountedReal> : public numeric_limits<double> {};

}  // namespace std
