#include "methods/rl/drqv2_flat.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace methods::rl {

FlatParams::FlatParams(std::vector<at::Tensor> params) : params_(std::move(params)) {
  if (params_.empty()) throw std::logic_error("FlatParams: no parameters");
  int64_t n = 0;
  for (const at::Tensor& p : params_) {
    if (p.scalar_type() != at::kFloat || p.device() != params_[0].device())
      throw std::logic_error("FlatParams: parameters must be float tensors on one device");
    offsets_.push_back(n);
    n += p.numel();
  }
  data_ = at::empty({n}, params_[0].options().requires_grad(false));
  grad_ = at::zeros({n}, data_.options());
  Rebind();
}

void FlatParams::Rebind() {
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < params_.size(); ++i) {
    at::Tensor& p = params_[i];
    const int64_t end = i + 1 < params_.size() ? offsets_[i + 1] : data_.numel();
    if (p.numel() != end - offsets_[i])
      throw std::logic_error(fmt::format("FlatParams: parameter {} has {} elements, the layout holds {}", i,
                                         p.numel(), end - offsets_[i]));
    at::Tensor view = View(data_, i);
    if (!p.is_same(view) && p.data_ptr() != view.data_ptr()) view.copy_(p);
    p.set_requires_grad(false);
    p.set_data(view);
  }
}

at::Tensor FlatParams::Span(const at::Tensor& buffer, size_t first, size_t count, at::IntArrayRef sizes) const {
  if (first + count > params_.size() || count == 0)
    throw std::logic_error(fmt::format("FlatParams: span [{}, {}) outside {} parameters", first, first + count,
                                       params_.size()));
  const int64_t end = first + count < params_.size() ? offsets_[first + count] : data_.numel();
  return buffer.narrow(0, offsets_[first], end - offsets_[first]).view(sizes);
}

at::Tensor FlatParams::View(const at::Tensor& buffer, size_t i) const {
  return Span(buffer, i, 1, params_[i].sizes());
}

size_t FlatParams::IndexOf(const at::Tensor& param) const {
  for (size_t i = 0; i < params_.size(); ++i)
    if (params_[i].unsafeGetTensorImpl() == param.unsafeGetTensorImpl()) return i;
  throw std::logic_error("FlatParams: the tensor is not one of these parameters");
}

FlatAdam::FlatAdam(FlatParams* params, double lr) : params_(params), lr_(lr) {
  exp_avg_ = at::zeros_like(params->data());
  exp_avg_sq_ = at::zeros_like(params->data());
  denom_ = at::empty_like(params->data());
}

void FlatAdam::Step() {
  torch::NoGradGuard no_grad;
  ++step_;
  const double bias_correction1 = 1 - std::pow(beta1_, static_cast<double>(step_));
  const double bias_correction2 = 1 - std::pow(beta2_, static_cast<double>(step_));
  const at::Tensor& g = params_->grad();
  exp_avg_.mul_(beta1_).add_(g, 1 - beta1_);
  exp_avg_sq_.mul_(beta2_).addcmul_(g, g, 1 - beta2_);
  at::sqrt_out(denom_, exp_avg_sq_);
  denom_.div_(std::sqrt(bias_correction2)).add_(eps_);
  at::Tensor p = params_->data();
  p.addcdiv_(exp_avg_, denom_, -lr_ / bias_correction1);
}

namespace {
std::string StateKey(const at::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }
}  // namespace

void FlatAdam::ExportState(torch::optim::Adam* opt) const {
  opt->state().clear();
  if (step_ == 0) return;
  for (const at::Tensor& p : opt->param_groups().at(0).params()) {
    const size_t i = params_->IndexOf(p);
    auto s = std::make_unique<torch::optim::AdamParamState>();
    s->step(step_);
    s->exp_avg(params_->View(exp_avg_, i));
    s->exp_avg_sq(params_->View(exp_avg_sq_, i));
    opt->state()[StateKey(p)] = std::move(s);
  }
}

void FlatAdam::ImportState(const torch::optim::Adam& opt) {
  torch::NoGradGuard no_grad;
  exp_avg_.zero_();
  exp_avg_sq_.zero_();
  step_ = 0;
  bool first = true;
  size_t found = 0;
  const auto& params = opt.param_groups().at(0).params();
  for (const at::Tensor& p : params) {
    auto it = opt.state().find(StateKey(p));
    if (it == opt.state().end()) continue;
    ++found;
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
    if (!first && s.step() != step_)
      throw std::runtime_error(fmt::format("Adam state: steps differ between parameters ({} and {})", step_, s.step()));
    first = false;
    step_ = s.step();
    const size_t i = params_->IndexOf(p);
    if (!s.exp_avg().sizes().equals(p.sizes()) || !s.exp_avg_sq().sizes().equals(p.sizes()))
      throw std::runtime_error("Adam state: a moment's shape differs from its parameter's");
    params_->View(exp_avg_, i).copy_(s.exp_avg());
    params_->View(exp_avg_sq_, i).copy_(s.exp_avg_sq());
  }
  if (found != 0 && found != params.size())
    throw std::runtime_error(fmt::format("Adam state: {} of {} parameters have a state", found, params.size()));
}

}  // namespace methods::rl
