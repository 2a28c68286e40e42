#include "components/spin/cvode_propagator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "components/spin/attitude.hpp"

namespace tidesurf {

namespace {
constexpr int kN = 7;  // state: q (w,x,y,z), omega (x,y,z)
}

struct CvodePropagator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  N_Vector dky = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;
  const RigidBodyModel* model = nullptr;
  std::string last_message;  // CVODE's own error text, captured instead of printed
  std::string rhs_error;     // exception text from the ephemeris/model, if any

  ~Impl() { release(); }
  void release() {
    if (mem) CVodeFree(&mem);
    if (nls) SUNNonlinSolFree(nls);
    if (y) N_VDestroy(y);
    if (atol) N_VDestroy(atol);
    if (dky) N_VDestroy(dky);
    if (ctx) SUNContext_Free(&ctx);
    mem = nullptr;
    nls = nullptr;
    y = atol = dky = nullptr;
    ctx = nullptr;
  }

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    // Exceptions must not cross CVODE's C frames: keep the text, report an unrecoverable
    // failure, and rethrow from advance_to().
    try {
      self->model->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    } catch (const std::exception& e) {
      self->rhs_error = e.what();
      return -1;
    }
    const double* d = N_VGetArrayPointer(ydot);
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(d[i])) {
        std::ostringstream m;
        m.precision(17);
        m << "non-finite derivative at t = " << t
          << " s (Earth at zero distance from the centre of mass, or a non-finite ephemeris)";
        self->rhs_error = m.str();
        return -1;
      }
    return 0;
  }

  static void on_error(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_message = std::string(module ? module : "") + "/" + (function ? function : "") +
                         ": " + (msg ? msg : "");
  }
};

CvodePropagator::CvodePropagator(RigidBodyModel model, CvodeOptions options)
    : SpinPropagator(std::move(model)), opt_(options), impl_(std::make_unique<Impl>()) {
  std::ostringstream bad;
  if (!(opt_.rtol > 0.0 && opt_.rtol < 1.0)) bad << "rtol = " << opt_.rtol << " (valid: 0 < rtol < 1)";
  else if (!(opt_.atol > 0.0)) bad << "atol = " << opt_.atol << " (valid: atol > 0)";
  else if (!(opt_.max_step >= 0.0)) bad << "max_step = " << opt_.max_step << " s (valid: >= 0, 0 = no limit)";
  else if (opt_.max_num_steps < 1) bad << "max_num_steps = " << opt_.max_num_steps << " (valid: >= 1)";
  else if (opt_.max_order < 1 || opt_.max_order > 12) bad << "max_order = " << opt_.max_order << " (valid: 1..12)";
  if (!bad.str().empty()) throw std::invalid_argument("spin.cvode: invalid option " + bad.str());
}

CvodePropagator::~CvodePropagator() = default;

std::string CvodePropagator::describe() const {
  std::ostringstream s;
  s << "cvode(adams, rtol=" << opt_.rtol << ", atol=" << opt_.atol << ", max_step=" << opt_.max_step
    << " s" << (opt_.exact_sync_points ? "" : ", free steps") << ")";
  return s.str();
}

void CvodePropagator::initialize(double t0, const Quat& q0, const Vec3& w0) {
  if (!std::isfinite(t0) || !q0.coeffs().allFinite() || !w0.allFinite() || !(q0.norm() > 0.0))
    throw std::invalid_argument("spin.cvode: initial state must be finite with a nonzero quaternion");
  Impl& im = *impl_;
  im.release();
  im.model = &model();
  im.last_message.clear();
  im.rhs_error.clear();
  auto check = [&](int flag, const char* what) {
    if (flag < 0) {
      std::ostringstream m;
      m << "spin.cvode: " << what << " failed (flag " << flag << "): " << im.last_message;
      throw SpinError(m.str());
    }
  };
  if (SUNContext_Create(nullptr, &im.ctx) != 0) throw SpinError("spin.cvode: SUNContext_Create failed");
  im.y = N_VNew_Serial(kN, im.ctx);
  im.atol = N_VNew_Serial(kN, im.ctx);
  im.dky = N_VNew_Serial(kN, im.ctx);
  if (!im.y || !im.atol || !im.dky) throw SpinError("spin.cvode: cannot allocate N_Vectors");
  const Quat q = q0.normalized();
  double* y = N_VGetArrayPointer(im.y);
  y[0] = q.w(); y[1] = q.x(); y[2] = q.y(); y[3] = q.z();
  for (int i = 0; i < 3; ++i) y[4 + i] = w0[i];
  std::copy(y, y + kN, y0_);
  // Absolute tolerance: quaternion components are O(1); omega is scaled by the spin rate so
  // atol means "relative to the spin" (a zero spin falls back to 1 rad/s, i.e. plain atol).
  const double wscale = w0.norm() > 0.0 ? w0.norm() : 1.0;
  double* a = N_VGetArrayPointer(im.atol);
  for (int i = 0; i < 4; ++i) a[i] = opt_.atol;
  for (int i = 4; i < kN; ++i) a[i] = opt_.atol * wscale;

  im.mem = CVodeCreate(CV_ADAMS, im.ctx);
  if (!im.mem) throw SpinError("spin.cvode: CVodeCreate failed");
  CVodeSetErrHandlerFn(im.mem, &Impl::on_error, &im);
  check(CVodeInit(im.mem, &Impl::rhs, t0, im.y), "CVodeInit");
  check(CVodeSetUserData(im.mem, &im), "CVodeSetUserData");
  check(CVodeSVtolerances(im.mem, opt_.rtol, im.atol), "CVodeSVtolerances");
  im.nls = SUNNonlinSol_FixedPoint(im.y, 0, im.ctx);
  if (!im.nls) throw SpinError("spin.cvode: SUNNonlinSol_FixedPoint failed");
  check(CVodeSetNonlinearSolver(im.mem, im.nls), "CVodeSetNonlinearSolver");
  check(CVodeSetMaxOrd(im.mem, opt_.max_order), "CVodeSetMaxOrd");
  if (opt_.max_step > 0.0) check(CVodeSetMaxStep(im.mem, opt_.max_step), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(im.mem, opt_.max_num_steps), "CVodeSetMaxNumSteps");

  seg_t0_.clear(); seg_t1_.clear(); seg_tn_.clear(); seg_order_.clear(); off_.clear(); coef_.clear();
  t_last_ = t0;
  set_span(t0, t0);
  initialized_ = true;
}

void CvodePropagator::record_step(double t_right) {
  Impl& im = *impl_;
  double tn = 0.0;
  int order = 0;
  CVodeGetCurrentTime(im.mem, &tn);
  CVodeGetLastOrder(im.mem, &order);
  seg_t0_.push_back(t_last_);
  seg_t1_.push_back(t_right);
  seg_tn_.push_back(tn);
  seg_order_.push_back(order);
  off_.push_back(coef_.size());
  double fact = 1.0;  // k!: CVodeGetDky returns the k-th derivative; store Taylor coefficients
  for (int k = 0; k <= order; ++k) {
    if (k > 0) fact *= k;
    const int flag = CVodeGetDky(im.mem, tn, k, im.dky);
    if (flag < 0) {
      std::ostringstream m;
      m << "spin.cvode: CVodeGetDky(k = " << k << ") failed: " << im.last_message;
      throw SpinError(m.str());
    }
    const double* d = N_VGetArrayPointer(im.dky);
    for (int i = 0; i < kN; ++i) coef_.push_back(d[i] / fact);
  }
  t_last_ = t_right;
}

void CvodePropagator::advance_to(double t) {
  if (!needs_advance(t)) return;
  Impl& im = *impl_;
  int flag = 0;
  if (opt_.exact_sync_points) {
    // The stop time makes t an exact recorded point (sync times are exact), and keeps CVODE
    // from stepping past it, where the ephemeris may not be defined.
    flag = CVodeSetStopTime(im.mem, t);
    if (flag < 0) fail(flag, t);
  }
  long taken = 0;
  double tret = t_last_;
  while (t_last_ < t) {
    if (taken >= opt_.max_num_steps) fail(CV_TOO_MUCH_WORK, t);
    flag = CVode(im.mem, t, im.y, &tret, CV_ONE_STEP);
    if (flag < 0) fail(flag, t);
    ++taken;
    if (flag == CV_TSTOP_RETURN) tret = t;
    record_step(tret);
  }
  set_span(span().first, t);
}

void CvodePropagator::interpolate(double t, double* y) const {
  if (seg_t1_.empty()) {
    std::copy(y0_, y0_ + kN, y);
    return;
  }
  auto it = std::lower_bound(seg_t1_.begin(), seg_t1_.end(), t);
  std::size_t i = it == seg_t1_.end() ? seg_t1_.size() - 1 : std::size_t(it - seg_t1_.begin());
  const double s = t - seg_tn_[i];
  const double* c = coef_.data() + off_[i];
  const int order = seg_order_[i];
  for (int j = 0; j < kN; ++j) {
    double v = c[order * kN + j];  // Horner in s
    for (int k = order - 1; k >= 0; --k) v = v * s + c[k * kN + j];
    y[j] = v;
  }
}

void CvodePropagator::fail(int flag, double t_target) {
  Impl& im = *impl_;
  double tcur = t_last_;
  if (im.mem) CVodeGetCurrentTime(im.mem, &tcur);
  char* name_c = CVodeGetReturnFlagName(flag);
  const std::string name = name_c ? name_c : "CV_UNKNOWN";
  std::free(name_c);
  std::string why, change;
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      why = "took max_num_steps = " + std::to_string(opt_.max_num_steps) +
            " internal steps without reaching the requested time";
      change = "raise max_num_steps, raise max_step, or loosen rtol/atol";
      break;
    case CV_TOO_MUCH_ACC:
      why = "the requested accuracy is finer than double precision can deliver here";
      change = "loosen rtol/atol (rtol >= 1e-13 is a practical floor)";
      break;
    case CV_ERR_FAILURE:
      why = "the local error test failed repeatedly or with the smallest possible step; the "
            "solution changes too fast or is singular (e.g. Earth very close to the centre)";
      change = "check the ephemeris and initial spin, loosen rtol/atol, or lower max_step";
      break;
    case CV_CONV_FAILURE:
      why = "the fixed-point corrector failed to converge repeatedly";
      change = "lower max_step (the problem may be stiffer than expected) or loosen rtol/atol";
      break;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
      why = "the equations of motion could not be evaluated: " +
            (im.rhs_error.empty() ? std::string("unknown reason") : im.rhs_error);
      change = "check the ephemeris over the window and the inertia tensor";
      break;
    case CV_ILL_INPUT:
      why = "CVODE rejected its input";
      change = "check rtol/atol/max_step and that the target time is valid";
      break;
    default:
      why = "CVODE failed";
      change = "loosen rtol/atol or lower max_step";
  }
  std::ostringstream m;
  m.precision(10);
  m << "spin.cvode: " << name << " at t = " << tcur << " s while advancing to " << t_target
    << " s: " << why << "; " << change << ".";
  if (!im.last_message.empty()) m << " [CVODE: " << im.last_message << "]";
  throw SpinError(m.str());
}

}  // namespace tidesurf
