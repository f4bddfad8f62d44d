// The O(n^2) neurocomputing Riccati solver against a dense double-precision transcription of
// the listing's NFIL* loop, its behaviour at the coded solution, the padding and symmetry.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "mcc/algo/nonlinear/riccati_network.hpp"
#include "reference.hpp"

namespace {

using namespace mcc::algo::nonlinear;
using mcc::test::nl::ChannelRef;
using mcc::test::nl::listing_nfil;
using mcc::test::nl::Md;

template <int N, int Np>
Md top_left(const typename RiccatiNetwork<N, Np>::Matrix& m) {
  return m.template topLeftCorner<N, N>().template cast<double>();
}

// One step at alpha = 0 from the coded P (which solves Eq. 4.2 to the data's precision) moves
// P by almost nothing; at alpha = alpha_max the same step moves it by orders of magnitude more.
template <int N, int Np>
void check_one_update_at_solution(const RiccatiChannelData<N>& d, const char* name) {
  const ChannelRef<N> c(d);
  for (int presentations : {3, N}) {
    Md p_ref = c.p0;
    listing_nfil(p_ref, c.a, c.s, c.r1, c.z, c.mu, 0.0, presentations);
    const double rel0 = (p_ref - c.p0).norm() / c.p0.norm();
    Md p_max = c.p0;
    listing_nfil(p_max, c.a, c.s, c.r1, c.z, c.mu, c.alpha_max, presentations);
    const double rel_max = (p_max - c.p0).norm() / c.p0.norm();

    RiccatiNetwork<N, Np> net(d, d.learning_rate);
    net.update(0.0f, presentations);
    const double rel_code = (top_left<N, Np>(net.solution()) - c.p0).norm() / c.p0.norm();
    std::printf(
        "[ figures ] %s, %d presentations: ||dP||/||P|| at alpha=0: %.2e (listing, double), "
        "%.2e (code, float); at alpha_max: %.2e\n",
        name, presentations, rel0, rel_code, rel_max);
    EXPECT_LT(rel0, 1e-7);
    EXPECT_LT(rel_code, 1e-6);
    EXPECT_GT(rel_max, 100.0 * rel0);
  }
}

TEST(RiccatiNetwork, OneUpdateFromTheCodedSolutionLeavesPAlmostUnchanged) {
  check_one_update_at_solution<11, 12>(kSurgeRiccati, "surge");
  check_one_update_at_solution<11, 12>(kSwayRiccati, "sway");
  check_one_update_at_solution<6, 6>(kHeaveRiccati, "heave");
  check_one_update_at_solution<5, 5>(kYawRiccati, "yaw");
}

// A random symmetric P near the solution, a random alpha in [0, alpha_max] and a learning rate
// large enough that the increment stands well above float rounding of P; the float O(n^2)
// update must reproduce the increment of the dense double listing transcription.
template <int N, int Np>
void check_against_listing(const RiccatiChannelData<N>& d, const char* name) {
  const ChannelRef<N> c(d);
  std::mt19937 rng(12345u);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    Md noise(N, N);
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i)
        noise(i, j) = uni(rng);
    noise = 0.5 * (noise + noise.transpose()).eval();
    // Perturbation of 1 % of the typical entry, P stays near the solution.
    Md p_start = c.p0 + 0.01 * (c.p0.norm() / N) * noise;
    const double alpha = 0.5 * (uni(rng) + 1.0) * c.alpha_max;
    const int presentations = trial % 2 == 0 ? 3 : N;

    // Round the start to float so that both sides start from the same P.
    typename RiccatiNetwork<N, Np>::Matrix pf = RiccatiNetwork<N, Np>::Matrix::Zero();
    pf.template topLeftCorner<N, N>() = p_start.cast<float>();
    p_start = pf.template topLeftCorner<N, N>().template cast<double>();

    // Learning rate giving ||dP|| ~ 1e-3 ||P||.
    Md probe = p_start;
    listing_nfil(probe, c.a, c.s, c.r1, c.z, 1.0, alpha, 1);
    const double mu = 1e-3 * p_start.norm() / (probe - p_start).norm();

    Md p_ref = p_start;
    listing_nfil(p_ref, c.a, c.s, c.r1, c.z, mu, alpha, presentations);
    RiccatiNetwork<N, Np> net(d, static_cast<float>(mu));
    net.set_solution(pf);
    net.update(static_cast<float>(alpha), presentations);
    const Md dp_ref = p_ref - p_start;
    const Md dp_code = top_left<N, Np>(net.solution()) - p_start;
    const double err = (dp_code - dp_ref).norm() / dp_ref.norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 2e-3) << name << " trial " << trial << " alpha " << alpha;
  }
  std::printf("[ figures ] %s: worst ||dP_code - dP_listing|| / ||dP_listing|| = %.2e\n", name,
              worst);
}

TEST(RiccatiNetwork, EqualsTheDenseListingTranscription) {
  check_against_listing<11, 12>(kSurgeRiccati, "surge");
  check_against_listing<11, 12>(kSwayRiccati, "sway");
  check_against_listing<6, 6>(kHeaveRiccati, "heave");
  check_against_listing<5, 5>(kYawRiccati, "yaw");
}

// The padded row/column (index 11 of 12) stays exactly zero and P stays exactly symmetric,
// while P moves a long way (alpha switching between 0 and alpha_max).
TEST(RiccatiNetwork, PaddingStaysExactlyZeroAndPStaysSymmetric) {
  RiccatiNetwork<11, 12> net(kSurgeRiccati, kSurgeRiccati.learning_rate);
  for (int k = 0; k < 5000; ++k) {
    const float alpha = (k / 500) % 2 == 0 ? kSurgeRiccati.alpha_max : 0.0f;
    net.update(alpha, k % 2 == 0 ? 3 : 11);
  }
  const auto& p = net.solution();
  ASSERT_TRUE(p.allFinite());
  EXPECT_GT((p.topLeftCorner<11, 11>() - net.initial_solution().topLeftCorner<11, 11>())
                .cwiseAbs()
                .maxCoeff(),
            1.0f);  // it did move
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(p(11, i), 0.0f);
    EXPECT_EQ(p(i, 11), 0.0f);
    for (int j = 0; j < 12; ++j)
      EXPECT_EQ(p(i, j), p(j, i));
  }
}

// With the seed learning rate the network moves P toward the solution of Eq. (4.2) at the
// present alpha: the residual at alpha_max falls (a sign slip in v, w or u would grow it).
template <int N, int Np>
void check_descends(const RiccatiChannelData<N>& d, const char* name, int steps) {
  const ChannelRef<N> c(d);
  RiccatiNetwork<N, Np> net(d, d.learning_rate);
  const double r0 = mcc::test::nl::riccati_residual(c.a, c.s, c.r1, c.p0, c.alpha_max).norm();
  for (int k = 0; k < steps; ++k)
    net.update(static_cast<float>(c.alpha_max), N);
  const double r1 =
      mcc::test::nl::riccati_residual(c.a, c.s, c.r1, top_left<N, Np>(net.solution()), c.alpha_max)
          .norm();
  std::printf("[ figures ] %s: ARE residual at alpha_max %.3e -> %.3e after %d steps\n", name, r0,
              r1, steps);
  EXPECT_LT(r1, 0.9 * r0);
}

TEST(RiccatiNetwork, DescendsTowardTheSolutionAtTheCurrentAlpha) {
  check_descends<11, 12>(kSurgeRiccati, "surge", 5000);
  check_descends<11, 12>(kSwayRiccati, "sway", 5000);
  check_descends<6, 6>(kHeaveRiccati, "heave", 5000);
  check_descends<5, 5>(kYawRiccati, "yaw", 5000);
}

TEST(RiccatiNetwork, PresentationsClampToTheChannelOrder) {
  EXPECT_EQ((RiccatiNetwork<11, 12>::clamp_presentations(3)), 3);
  EXPECT_EQ((RiccatiNetwork<11, 12>::clamp_presentations(12)), 11);
  EXPECT_EQ((RiccatiNetwork<6>::clamp_presentations(1 << 30)), 6);
  EXPECT_EQ((RiccatiNetwork<5>::clamp_presentations(0)), 1);
}

}  // namespace
