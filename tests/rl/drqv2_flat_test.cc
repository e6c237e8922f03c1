// Flat parameter buffers (views, rebinding after a load) and the flat Adam / Polyak steps against torch's.
#include "methods/rl/drqv2_flat.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace methods::rl {
namespace {

std::vector<torch::Tensor> Params() {
  torch::manual_seed(3);
  return {torch::randn({4, 3}), torch::randn({4}), torch::randn({2, 5, 3}), torch::randn({7})};
}

TEST(FlatParams, ParametersAreViewsOfOneBufferAndRebindAfterTheirStorageIsReplaced) {
  std::vector<torch::Tensor> p = Params();
  const torch::Tensor first = p[0].clone();
  FlatParams f(p);
  EXPECT_EQ(f.data().numel(), 12 + 4 + 30 + 7);
  EXPECT_TRUE(torch::equal(p[0], first));
  EXPECT_FALSE(p[0].requires_grad());
  f.data().fill_(2.0f);
  EXPECT_EQ(p[2].sum().item<float>(), 60.0f);  // p[2] reads the buffer
  EXPECT_TRUE(f.Span(f.data(), 0, 2, {16}).equal(torch::full({16}, 2.0f)));
  EXPECT_EQ(f.IndexOf(p[3]), 3u);
  p[1].set_(torch::arange(4, torch::kFloat));  // what Module::load does to a parameter
  f.Rebind();
  EXPECT_TRUE(f.View(f.data(), 1).equal(torch::arange(4, torch::kFloat)));
  f.data().zero_();
  EXPECT_EQ(p[1].abs().sum().item<float>(), 0.0f);  // a view again
  EXPECT_THROW(f.Span(f.data(), 3, 2, {7}), std::logic_error);
}

TEST(FlatAdam, StepsMatchTorchAdamAndItsStateRoundTripsThroughTorchsFormat) {
  std::vector<torch::Tensor> flat_p = Params(), ref_p;
  for (auto& t : flat_p) ref_p.push_back(t.clone().requires_grad_(true));
  FlatParams f(flat_p);
  FlatAdam adam(&f, 1e-3);
  torch::optim::Adam ref(ref_p, torch::optim::AdamOptions(1e-3));
  for (int step = 0; step < 25; ++step) {
    double sq = 0;
    for (size_t i = 0; i < ref_p.size(); ++i) {
      torch::Tensor g = torch::randn(ref_p[i].sizes());
      f.View(f.grad(), i).copy_(g);
      ref_p[i].mutable_grad() = g;
      sq += g.pow(2).sum().item<double>();
    }
    EXPECT_NEAR(adam.Step(), std::sqrt(sq), 1e-5 * std::sqrt(sq));
    ref.step();
  }
  for (size_t i = 0; i < ref_p.size(); ++i) EXPECT_TRUE(torch::allclose(flat_p[i], ref_p[i], 1e-5, 1e-7)) << i;
  // Export into an Adam over the flat parameters, import into a fresh FlatAdam: same moments and steps.
  torch::optim::Adam holder(flat_p, torch::optim::AdamOptions(1e-3));
  adam.ExportState(&holder);
  ASSERT_EQ(holder.state().size(), flat_p.size());
  FlatAdam again(&f, 1e-3);
  again.ImportState(holder);
  EXPECT_EQ(again.steps(), 25);
  torch::Tensor saved = f.data().clone();
  adam.Step();
  torch::Tensor after_first = f.data().clone();
  f.data().copy_(saved);
  again.Step();
  EXPECT_TRUE(torch::equal(f.data(), after_first));
}

TEST(FlatAdam, PolyakUpdateMovesTheTargetByTau) {
  FlatParams src(Params()), dst(Params());
  dst.data().zero_();
  PolyakUpdate(src, &dst, 0.25);
  EXPECT_TRUE(torch::allclose(dst.data(), src.data() * 0.25));
}

}  // namespace
}  // namespace methods::rl
