// The CNN cell of Eq. 5.1 (docs/MODEL.md §4): a two-state oscillator
//   dx1/dt = -x1 + (1+mu+eps) y1 - s1 y2 + i1
//   dx2/dt = -x2 + s2 y1 + (1+mu-eps) y2 + i2,      y = output(x)
// Everything here is in model time units (the network applies the time scale).
#pragma once

#include <Eigen/Core>

namespace hexafly {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

enum class CellOutput {
    Tanh,             ///< y = tanh(x): the paper's choice
    PiecewiseLinear,  ///< y = (|x+1| - |x-1|)/2: the original CNN output
};

/// Parameters of one cell (all dimensionless). Defaults are the paper's.
struct CellParams {
    double mu = 0.23;  ///< self-feedback excess: A11 = A22 = 1 + mu
    double eps = 0.0;  ///< asymmetry of the self-feedback
    double s1 = 1.0;   ///< cross coupling x2 -> x1 (enters as -s1)
    double s2 = 1.0;   ///< cross coupling x1 -> x2
    double i1 = 0.0;   ///< bias of x1
    double i2 = 0.0;   ///< bias of x2
    CellOutput output = CellOutput::Tanh;
};

/// Output nonlinearity y(x) of one state variable.
double cellOutput(CellOutput kind, double x);
/// Derivative dy/dx of the output nonlinearity.
double cellOutputSlope(CellOutput kind, double x);

/// The 2x2 template matrix A of f(x) = -x + A y(x) + i.
Mat2 cellTemplate(const CellParams& p);

/// Vector field f(x) of one free cell (model time units).
inline Vec2 cellField(const CellParams& p, const Mat2& a, const Vec2& x) {
    const Vec2 y(cellOutput(p.output, x.x()), cellOutput(p.output, x.y()));
    return -x + a * y + Vec2(p.i1, p.i2);
}
Vec2 cellField(const CellParams& p, const Vec2& x);

/// Jacobian df/dx at x.
Mat2 cellJacobian(const CellParams& p, const Vec2& x);

/// sup over the state space of the largest eigenvalue of the symmetric part of the Jacobian
/// (docs/MODEL.md §4). The symmetric part is affine in the output slopes (a1, a2), which range over
/// [0, 1] for both output functions, and the largest eigenvalue of a symmetric matrix is
/// convex; so the supremum is attained at a corner of the unit square. Exact, not a grid.
double supSymmetricJacobianEigenvalue(const CellParams& p);

/// Properties of the free cell's limit cycle, measured by integrating it (RK4).
struct CycleProperties {
    double period = 0;           ///< model time units (7.80023 for the default cell)
    double x1Amplitude = 0;      ///< max |x1| on the cycle
    double outputAmplitude = 0;  ///< Y = max y(x1) on the cycle; normalises the primitives
    Vec2 pStar{0, 0};            ///< where the cycle crosses x2 = 0 with x1 > 0 (theta = 0)
};

/// Integrates one free cell to its limit cycle and measures it. Throws std::invalid_argument
/// when the parameters give no oscillation (e.g. mu <= 0 with the default couplings).
CycleProperties measureFreeCycle(const CellParams& p);

}  // namespace hexafly
