// Bindings: the observer, the command filter, the compensator and the L1 solver, one by one.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "conversions.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_components(py::module_& m) {
    // -- components
    py::class_<FiniteTimeDisturbanceObserver>(m, "FiniteTimeDisturbanceObserver",
                                              "FTDO (9)-(11), (S-1): a super-twisting observer on the momentum.")
        .def(py::init([](const std::optional<VesselModel>& model, const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<FiniteTimeDisturbanceObserver>(
                     model_or_default(model), params_or_default<DisturbanceObserverParams>(params, changes));
             }),
             py::arg("model") = py::none(), py::arg("params") = py::none(),
             "params: DisturbanceObserverParams (default: the paper's), changed by keyword (kappa1=...).")
        .def(
            "reset",
            [](FiniteTimeDisturbanceObserver& o, ArrayLike nu0, OptionalArrayLike d_hat0) {
                const Vec3 n = vec3(nu0, "nu0"), d = d_hat0.is_none() ? Vec3::Zero() : vec3(d_hat0, "d_hat0");
                require_finite(n, "nu0");  // a non-finite initial state would never recover
                require_finite(d, "d_hat0");
                o.reset(n, d);
            },
            py::arg("nu0"), py::arg("d_hat0") = py::none(), "p(0) = M nu0, d_hat(0) = d_hat0 (default 0).")
        .def(
            "step",
            [](FiniteTimeDisturbanceObserver& o, ArrayLike nu, ArrayLike tau, double h) {
                require_positive_h(h);
                const Vec3 n = vec3(nu, "nu"), t = vec3(tau, "tau_applied");
                require_finite(n, "nu");
                require_finite(t, "tau_applied");
                const Status s = o.step(n, t, h);
                if (s != Status::Ok) throw py::value_error(std::string("step rejected: ") + status_message(s));
                return out(o.d_hat());
            },
            py::arg("nu"), py::arg("tau_applied"), py::arg("h"),
            "Advance over a period h with tau_applied held, to the new measurement nu; returns d_hat.")
        .def_property_readonly("d_hat", [](const FiniteTimeDisturbanceObserver& o) { return out(o.d_hat()); })
        .def_property_readonly("momentum_estimate",
                               [](const FiniteTimeDisturbanceObserver& o) { return out(o.momentum_estimate()); })
        .def_property_readonly("momentum_error",
                               [](const FiniteTimeDisturbanceObserver& o) { return out(o.momentum_error()); });

    py::class_<LevantDifferentiator>(m, "LevantDifferentiator", "Finite-time command filter (27), (S-2).")
        .def(py::init([](const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<LevantDifferentiator>(
                     params_or_default<LevantDifferentiatorParams>(params, changes));
             }),
             py::arg("params") = py::none(),
             "params: LevantDifferentiatorParams (default: the paper's), changed by keyword (l1=...).")
        .def(
            "reset",
            [](LevantDifferentiator& f, ArrayLike a) {
                const Vec3 a0 = vec3(a, "alpha0");
                require_finite(a0, "alpha0");
                f.reset(a0);
            },
            py::arg("alpha0"), "beta(0) = alpha0, w(0) = 0.")
        .def(
            "step",
            [](LevantDifferentiator& f, ArrayLike alpha, double h) {
                require_positive_h(h);
                const Vec3 a = vec3(alpha, "alpha");
                require_finite(a, "alpha");
                FilterOutput o;
                const Status s = f.step(a, h, o);
                if (s != Status::Ok) throw py::value_error(std::string("step rejected: ") + status_message(s));
                return py::make_tuple(out(o.beta), out(o.beta_dot));
            },
            py::arg("alpha"), py::arg("h"), "One sample; returns (beta, beta_dot).")
        .def_property_readonly("beta", [](const LevantDifferentiator& f) { return out(f.beta()); })
        .def_property_readonly("w", [](const LevantDifferentiator& f) { return out(f.w()); });

    py::class_<FilterErrorCompensator>(m, "FilterErrorCompensator", "Filter-error compensation (S-3), (S-4).")
        .def(py::init([](const std::optional<VesselModel>& model, const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<FilterErrorCompensator>(
                     model_or_default(model), params_or_default<FilterCompensatorParams>(params, changes));
             }),
             py::arg("model") = py::none(), py::arg("params") = py::none(),
             "params: FilterCompensatorParams (default: the paper's), changed by keyword (k1=...).")
        .def("reset", &FilterErrorCompensator::reset, "xi(0) = 0.")
        .def(
            "step",
            [](FilterErrorCompensator& c, double psi, ArrayLike filter_error, double h) {
                require_positive_h(h);
                const Vec3 e = vec3(filter_error, "filter_error");
                require_finite(e, "filter_error");
                if (!std::isfinite(psi)) throw py::value_error("psi must be finite, got " + detail::format_value(psi));
                const Status s = c.step(rotation(psi), e, h);
                if (s != Status::Ok) throw py::value_error(std::string("step rejected: ") + status_message(s));
                return py::make_tuple(out(c.xi1()), out(c.xi2()));
            },
            py::arg("psi"), py::arg("filter_error"), py::arg("h"),
            "Advance xi over h with R = R(psi) and filter_error = beta - alpha; returns (xi1, xi2).")
        .def_property_readonly("xi1", [](const FilterErrorCompensator& c) { return out(c.xi1()); })
        .def_property_readonly("xi2", [](const FilterErrorCompensator& c) { return out(c.xi2()); });

    py::class_<L1QuadraticSolver3>(m, "L1QuadraticSolver3",
                                   "Exact minimizer of 1/2 x'Ax - c'x + sum lambda_i |x_i| (A SPD, 3 variables).")
        .def(py::init([](ArrayLike A) {
                 const Mat3 a = mat3(A, "A");
                 if (!a.allFinite() || (a - a.transpose()).cwiseAbs().maxCoeff() > 1e-12 * a.cwiseAbs().maxCoeff() ||
                     a.llt().info() != Eigen::Success)
                     throw py::value_error("A must be symmetric positive definite and finite");
                 auto s = std::make_unique<L1QuadraticSolver3>();
                 s->set_matrix(a);
                 return s;
             }),
             py::arg("A"))
        .def_property_readonly("A", [](const L1QuadraticSolver3& s) { return out(s.matrix()); })
        .def(
            "solve",
            [](const L1QuadraticSolver3& s, ArrayLike c, ArrayLike lam) {
                const Vec3 l = vec3(lam, "lam", true);
                if (!(l.array() >= 0.0).all() || !l.allFinite()) throw py::value_error("lam must be >= 0 and finite");
                const Vec3 cv = vec3(c, "c");
                require_finite(cv, "c");
                return out(s.solve(cv, l));
            },
            py::arg("c"), py::arg("lam"))
        .def(
            "optimality_residual",
            [](const L1QuadraticSolver3& s, ArrayLike x, ArrayLike c, ArrayLike lam) {
                return s.optimality_residual(vec3(x, "x"), vec3(c, "c"), vec3(lam, "lam", true));
            },
            py::arg("x"), py::arg("c"), py::arg("lam"))
        .def(
            "cost",
            [](const L1QuadraticSolver3& s, ArrayLike x, ArrayLike c, ArrayLike lam) {
                return s.cost(vec3(x, "x"), vec3(c, "c"), vec3(lam, "lam", true));
            },
            py::arg("x"), py::arg("c"), py::arg("lam"));
}
