#pragma once
// WINIT4 (listing 8.20): every coefficient of the nonlinear motion cueing algorithm NEWOPT4, as
// typed constexpr data with the seed's variable names in the comments.
//
// Each of the four Riccati channels (Section 4.1, Eq. 4.1-4.6) carries the augmented system of
// Telban and Cardullo: vestibular error states x_e, platform states x_d (integral of position,
// position, velocity for the translational channels; angle for yaw) and the input-model states.
//   surge/pitch (X): 11 states = x_e(6), x_d(3), input(2)   -> XX(9) of STATE4
//   sway/roll   (Y): 11 states, same structure               -> XY(9)
//   heave       (Z):  6 states = x_e(2), x_d(3), input(1)    -> XZ(5)
//   yaw         (R):  5 states = x_e(3), x_d(1), input(1)    -> XR(4)
//
// Storage follows the listing:
//  - 2-D DATA arrays (APX, AVX, BVX, ...) are filled column by column, so each printed row of
//    the listing is a COLUMN: the arrays below are column-major in exactly the printed order.
//  - Symmetric matrices (S = BRB*VEC, R1' = R1P*VEC, P = P*VEC, Z = Z*VEC) are packed lower
//    triangles by columns, 1-based index (J-1)*N - J*(J-1)/2 + I for I >= J (WINIT4's loops).
//
// Errata applied here (see the report / docs/errata.md):
//  - NFILX tests ALPMAX, which WINIT4 never sets: it is WINIT4's ALPXMAY (1.0), one variable.
//  - WINIT4 fills "BRBVEC" for the surge channel; the unpacking loop reads BRBXVEC: one array.
//  - MU*, K1X..K3R are REAL (implicit typing would make them INTEGER and MU* zero).
//  - The OCR lost excitatory-vector data. ZXVEC prints 59 of its 66 values (column 5, seven
//    values, is missing whole); ZYVEC prints 47 (one -1 of column 3 and columns 4, 5, 9). Every
//    surviving column follows one pattern, which restores the gaps: Z(J,J) = 1, Z(11,J) = +1 for
//    J <= 6 and -1 for J > 6, -1 elsewhere. Row 11 therefore differs from the plain bi-polar
//    vectors of Eq. (4.4); the listing's data wins. ZZVEC and ZRVEC are complete (plain Eq. 4.4).

#include <array>

#include "mcc/algo/common/augmented_turbulence.hpp"
#include "mcc/algo/common/input_scaling.hpp"

namespace mcc::algo::nonlinear {

// Number of elements of a packed symmetric N x N matrix.
constexpr int packed_size(int n) noexcept {
  return n * (n + 1) / 2;
}

// 0-based form of WINIT4's packed index (J-1)*N - J*(J-1)/2 + I, for row i >= column j.
constexpr int packed_index(int n, int i, int j) noexcept {
  return i >= j ? j * n - j * (j + 1) / 2 + i : i * n - i * (i + 1) / 2 + j;
}

template <int N>
using PackedSymmetric = std::array<float, static_cast<std::size_t>(packed_size(N))>;
template <int N>
using ColumnMajor = std::array<float, static_cast<std::size_t>(N* N)>;

// WINIT4's unpacking loop (X(I,J) = XVEC(...); X(J,I) = X(I,J)) into a dense column-major array.
template <int N>
constexpr ColumnMajor<N> unpack_symmetric(const PackedSymmetric<N>& packed) noexcept {
  ColumnMajor<N> dense{};
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      dense[static_cast<std::size_t>(j * N + i)] =
          packed[static_cast<std::size_t>(packed_index(N, i, j))];
    }
  }
  return dense;
}

// The data of one neurocomputing Riccati solver NFILX / NFILY / NFILZ / NFILR.
template <int N>
struct RiccatiChannelData {
  static constexpr int kStates = N;
  ColumnMajor<N> system_matrix;         // A' (AP*), alpha = 0
  PackedSymmetric<N> control_weight;    // S = B R2^-1 B^T (BRB*VEC)
  PackedSymmetric<N> state_weight;      // R1' (R1P*VEC)
  PackedSymmetric<N> initial_solution;  // P(alpha = 0) (P*VEC), reloaded in RESET
  PackedSymmetric<N> excitatory;        // Z (Z*VEC): presentation L uses row L
  float learning_rate;                  // MU* at DT = 0.016 s (Eq. 4.6)
  float alpha_max;                      // ALP*MAX (Eq. 4.1 clamp)
};

// STATE4 data of the 9th-order surge/pitch and sway/roll filters (Eq. 4.9, 4.10).
struct TiltChannelFilterData {
  std::array<float, 36> vestibular_matrix;      // A_v (AV*), 6x6 column-major
  std::array<float, 12> vestibular_input;       // B_v (BV*), 6x2 column-major
  std::array<float, 6> cross_weight;            // D_v^T Q C_v (DQC*), enters row 1 of K1
  std::array<float, 2> control_weight_inverse;  // R2^-1 (R2I*), diagonal
};

// STATE4 data of the 5th-order heave filter. R2 is not in the listing: unity.
struct HeaveFilterData {
  std::array<float, 4> vestibular_matrix;  // A_v (AVZ), 2x2 column-major
  std::array<float, 2> vestibular_input;   // B_v (BVZ)
};

// STATE4 data of the 4th-order yaw filter.
struct YawFilterData {
  std::array<float, 9> vestibular_matrix;  // A_v (AVR), 3x3 column-major
  std::array<float, 3> vestibular_input;   // B_v (BVR)
  std::array<float, 3> cross_weight;       // D_v^T Q C_v (DQCR), enters K1
  float input_cross_weight;                // D_v^T Q D_v (DQDR), enters K3 with a minus sign
  float control_weight_inverse;            // R2^-1 (R2IR)
};

// Weights of the prescribed nonlinearity alpha = x_d^T Q2 x_d (Eq. 4.1) on the previous
// desired platform states (comint2): position and velocity.
struct AlphaWeights {
  float position;  // Q2*(1)
  float velocity;  // Q2*(2)
};

// ---------------------------------------------------------------------------------------------
// Riccati channels (NFILX, NFILY, NFILZ, NFILR)
// ---------------------------------------------------------------------------------------------

// clang-format off
inline constexpr RiccatiChannelData<11> kSurgeRiccati = {
    // A' (APX): system matrix, column-major exactly as DATA fills it (each printed row of the
    // listing is a column). The diagonal is A'O (APXO) before alpha is added.
    .system_matrix = {
      0.35214308f, -1.72273247f, 0.43037039f, -2.38099014f, 1.90345806f, -1.44348410f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 1
      0.60755620f, -1.99016155f, 0.42784160f, -2.36134755f, 1.89792591f, -1.45137984f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 2
      0.00000000f, 0.00000000f, 0.00000000f, -0.50000000f, 0.50000000f, -0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 3
      0.17753181f, -0.42963264f, -0.00091112f, -0.00975847f, 0.18117108f, 0.74938368f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 4
      0.84419847f, 0.23703402f, -0.00091112f, 0.19024153f, -0.01882892f, 0.08271701f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 5
      -0.37464499f, 1.04552994f, -0.43677819f, 2.29193764f, -2.05630186f, 0.75422005f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 6
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 7
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 1.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 8
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.0000f, 1.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 9
      -0.00024842f, 0.00052276f, -0.00016391f, 0.00089035f, -0.00074143f, 0.00054140f, 0.0000f, 0.0000f, 0.0000f, -1.000000f, 0.0000f,  // column 10
      -1.33333333f, -1.33333333f, 0.00000000f, -0.20000000f, 0.20000000f, 1.33333333f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, -3.14159265f,  // column 11
    },
    // S = B R2^-1 B^T (printed DATA BRBVEC = BRBXVEC), packed lower triangle by columns.
    .control_weight = {
      1.77925517f, 1.77466884f, 0.00097480f, 0.26137162f, -0.26225730f, -1.78099759f, 0.0000f, 0.0000f, 1.33333333f, 0.0000f, 0.0000f,  // column 1 (rows 1..11)
      1.78432002f, -0.00205131f, 0.27780923f, -0.27594547f, -1.77100221f, 0.0000f, 0.0000f, 1.33333333f, 0.0000f, 0.0000f,  // column 2 (rows 2..11)
      0.00064319f, -0.00349374f, 0.00290936f, -0.00212447f, 0.0000f, 0.0000f, -0.00000000f, 0.0000f, 0.0000f,  // column 3 (rows 3..11)
      0.05897769f, -0.05580338f, -0.25512671f, 0.0000f, 0.0000f, 0.20000000f, 0.0000f, 0.0000f,  // column 4 (rows 4..11)
      0.05316003f, 0.25705694f, 0.0000f, 0.0000f, -0.20000000f, 0.0000f, 0.0000f,  // column 5 (rows 5..11)
      1.78479499f, 0.0000f, 0.0000f, -1.33333333f, 0.0000f, 0.0000f,  // column 6 (rows 6..11)
      0.0000f, 0.0000f, 0.00000000f, 0.0000f, 0.0000f,  // column 7 (rows 7..11)
      0.0000f, 0.00000000f, 0.0000f, 0.0000f,  // column 8 (rows 8..11)
      1.00000000f, 0.0000f, 0.0000f,  // column 9 (rows 9..11)
      0.0000f, 0.0000f,  // column 10 (rows 10..11)
      0.0000f,  // column 11 (rows 11..11)
    },
    // R1' (R1PXVEC), packed.
    .state_weight = {
      12.10587580f, 13.94623075f, -0.00000000f, 0.66307892f, 0.66307892f, -7.44252436f, 0.0000f, 0.0000f, 0.0000f, 0.10967645f, 0.0000f,  // column 1 (rows 1..11)
      16.06665966f, -0.00000000f, 0.76398942f, 0.76398942f, -8.57318831f, 0.0000f, 0.0000f, 0.0000f, 0.10903201f, 0.0000f,  // column 2 (rows 2..11)
      0.00000000f, -0.00000000f, -0.00000000f, 0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.00000000f, 0.0000f,  // column 3 (rows 3..11)
      0.03635800f, 0.03635800f, -0.40737763f, 0.0000f, 0.0000f, 0.0000f, -0.00023219f, 0.0000f,  // column 4 (rows 4..11)
      0.03635800f, -0.40737763f, 0.0000f, 0.0000f, 0.0000f, -0.00023219f, 0.0000f,  // column 5 (rows 5..11)
      4.57748825f, 0.0000f, 0.0000f, 0.0000f, -0.11130943f, 0.0000f,  // column 6 (rows 6..11)
      8.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 7 (rows 7..11)
      4.00000000f, 0.0000f, 0.0000f, 0.0000f,  // column 8 (rows 8..11)
      1.00000000f, 0.0000f, 0.0000f,  // column 9 (rows 9..11)
      1.0000f, 0.00000000f,  // column 10 (rows 10..11)
      0.0000f,  // column 11 (rows 11..11)
    },
    // Initial Riccati solution P(alpha = 0) computed off-line (PXVEC), packed.
    .initial_solution = {
      8.30351624f, 8.09520238f, 1.68093020f, -4.48023672f, 3.57953908f, -8.19270520f, -8.31577879f, -20.67790997f, -24.24095727f, -0.01780137f, -6.16084104f,  // column 1 (rows 1..11)
      8.45574766f, 1.51070523f, -3.37329594f, 4.57329645f, -7.94167444f, -8.30831437f, -20.63973845f, -24.12921925f, -0.01780718f, -6.12895412f,  // column 2 (rows 2..11)
      0.71635788f, -0.98991751f, 1.20003026f, -2.39658160f, -1.74100084f, -4.45442250f, -5.59861393f, -0.02613645f, -1.44219625f,  // column 3 (rows 3..11)
      4.49770413f, 0.18951117f, 4.17497242f, 4.01767838f, 10.33185268f, 12.56415459f, 0.02169120f, 3.19600160f,  // column 4 (rows 4..11)
      5.44431336f, -4.99112805f, -4.13378917f, -10.88195613f, -13.90068610f, -0.02161095f, -3.56872382f,  // column 5 (rows 5..11)
      9.64863006f, 8.43067234f, 21.23134650f, 25.64717081f, 0.01771985f, 6.55535001f,  // column 6 (rows 6..11)
      23.81195147f, 33.64457162f, 29.33323432f, 0.00748064f, 6.63816656f,  // column 7 (rows 7..11)
      71.85128707f, 71.56090170f, 0.03103290f, 16.77905545f,  // column 8 (rows 8..11)
      82.30634518f, 0.06573714f, 19.98961531f,  // column 9 (rows 9..11)
      0.49999450f, 0.01797396f,  // column 10 (rows 10..11)
      5.06794969f,  // column 11 (rows 11..11)
    },
    // Bi-polar excitatory vectors (['1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '1.0', '-1.0', '1.0']), packed; presentation L uses row L of Z.
    .excitatory = {
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 1 (rows 1..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 2 (rows 2..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 3 (rows 3..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 4 (rows 4..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 5 (rows 5..11) RESTORED: lost whole in the OCR
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 6 (rows 6..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f,  // column 7 (rows 7..11)
      1.0f, -1.0f, -1.0f, -1.0f,  // column 8 (rows 8..11)
      1.0f, -1.0f, -1.0f,  // column 9 (rows 9..11)
      1.0f, -1.0f,  // column 10 (rows 10..11)
      1.0f,  // column 11 (rows 11..11)
    },
    .learning_rate = 4.0E-6f,  // MUX
    .alpha_max = 1.0f,      // ALPXMAY (NFILX tests ALPMAX: the same variable)
};
// clang-format on

// clang-format off
inline constexpr RiccatiChannelData<11> kSwayRiccati = {
    // A' (APY): system matrix, column-major exactly as DATA fills it (each printed row of the
    // listing is a column). The diagonal is A'O (APYO) before alpha is added.
    .system_matrix = {
      -0.48601433f, 1.50095561f, 0.43295640f, -2.00166583f, 2.30852675f, 0.93783312f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 1
      -0.22785440f, 1.23627334f, 0.43548518f, -2.00719798f, 2.32816934f, 0.92719057f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 2
      0.00000000f, 0.00000000f, 0.00000000f, -0.50000000f, 0.50000000f, -0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 3
      0.17852148f, -0.42864297f, 0.00091112f, -0.01882892f, 0.19024153f, 0.74839400f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 4
      0.84518815f, 0.23802370f, 0.00091112f, 0.18117108f, -0.00975847f, 0.08172733f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 5
      0.47047268f, -2.17119788f, -0.42654860f, 1.84882203f, -2.39757925f, -1.63405743f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 6
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 7
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 1.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 8
      0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.00000000f, 0.0000f, 1.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 9
      -0.00007038f, 0.00070080f, 0.00016391f, -0.00074143f, 0.00089035f, 0.00036336f, 0.0000f, 0.0000f, 0.0000f, -1.000000f, 0.0000f,  // column 10
      -1.33333333f, -1.33333333f, 0.00000000f, -0.20000000f, 0.20000000f, 1.33333333f, 0.0000f, 0.0000f, 0.0000f, 0.0000f, -3.14159265f,  // column 11
    },
    // S = B R2^-1 B^T (BRBYVEC), packed lower triangle by columns.
    .control_weight = {
      1.77789635f, 1.77659704f, -0.00027616f, 0.26791584f, -0.26816675f, -1.77838998f, 0.0000f, 0.0000f, 1.33333333f, 0.0000f, 0.0000f,  // column 1 (rows 1..11)
      1.78953524f, 0.00274996f, 0.25422767f, -0.25172914f, -1.77168162f, 0.0000f, 0.0000f, 1.33333333f, 0.0000f, 0.0000f,  // column 2 (rows 2..11)
      0.00064319f, -0.00290936f, 0.00349374f, 0.00142583f, 0.0000f, 0.0000f, -0.00000000f, 0.0000f, 0.0000f,  // column 3 (rows 3..11)
      0.05316003f, -0.05580338f, -0.27311620f, 0.0000f, 0.0000f, 0.20000000f, 0.0000f, 0.0000f,  // column 4 (rows 4..11)
      0.05897769f, 0.27441166f, 0.0000f, 0.0000f, -0.20000000f, 0.0000f, 0.0000f,  // column 5 (rows 5..11)
      1.78093859f, 0.0000f, 0.0000f, -1.33333333f, 0.0000f, 0.0000f,  // column 6 (rows 6..11)
      0.0000f, 0.0000f, 0.00000000f, 0.0000f, 0.0000f,  // column 7 (rows 7..11)
      0.0000f, 0.00000000f, 0.0000f, 0.0000f,  // column 8 (rows 8..11)
      1.00000000f, 0.0000f, 0.0000f,  // column 9 (rows 9..11)
      0.0000f, 0.0000f,  // column 10 (rows 10..11)
      0.0000f,  // column 11 (rows 11..11)
    },
    // R1' (R1PYVEC), packed.
    .state_weight = {
      8.63477261f, 7.08082902f, 0.00000000f, -0.55988506f, -0.55988506f, -12.57237449f, 0.0000f, 0.0000f, 0.0000f, -0.11033547f, 0.0000f,  // column 1 (rows 1..11)
      5.80695939f, 0.00000000f, -0.45897456f, -0.45897456f, -10.30873990f, 0.0000f, 0.0000f, 0.0000f, -0.11097991f, 0.0000f,  // column 2 (rows 2..11)
      0.00000000f, -0.00000000f, -0.00000000f, -0.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.00000000f, 0.0000f,  // column 3 (rows 3..11)
      0.03635800f, 0.03635800f, 0.81558635f, 0.0000f, 0.0000f, 0.0000f, -0.00023219f, 0.0000f,  // column 4 (rows 4..11)
      0.03635800f, 0.81558635f, 0.0000f, 0.0000f, 0.0000f, -0.00023219f, 0.0000f,  // column 5 (rows 5..11)
      18.30829171f, 0.0000f, 0.0000f, 0.0000f, 0.10870250f, 0.0000f,  // column 6 (rows 6..11)
      8.00000000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 7 (rows 7..11)
      4.00000000f, 0.0000f, 0.0000f, 0.0000f,  // column 8 (rows 8..11)
      1.00000000f, 0.0000f, 0.0000f,  // column 9 (rows 9..11)
      1.0000f, 0.00000000f,  // column 10 (rows 10..11)
      0.0000f,  // column 11 (rows 11..11)
    },
    // Initial Riccati solution P(alpha = 0) computed off-line (PYVEC), packed.
    .initial_solution = {
      8.78919914f, 8.64675152f, 2.04454782f, -5.18310331f, 3.53876667f, -7.88399752f, -8.38739821f, -21.02141997f, -25.10394095f, 0.01775090f, -6.40258907f,  // column 1 (rows 1..11)
      9.07316301f, 2.21477279f, -4.18934594f, 4.64570745f, -7.69883299f, -8.39486263f, -21.05959150f, -25.21567898f, 0.01774509f, -6.43447599f,  // column 2 (rows 2..11)
      0.71635788f, -1.20003026f, 0.98991751f, -1.32889642f, -1.74100084f, -4.45442250f, -5.59861393f, 0.02613645f, -1.44219625f,  // column 3 (rows 3..11)
      5.44431336f, 0.18951117f, 3.77151434f, 4.13378917f, 10.88195613f, 13.90068610f, -0.02161095f, 3.56872382f,  // column 4 (rows 4..11)
      4.49770413f, -3.84403097f, -4.01767838f, -10.33185268f, -12.56415459f, 0.02169120f, -3.19600160f,  // column 5 (rows 5..11)
      8.54553179f, 8.27250466f, 20.46798345f, 23.69772741f, -0.01783242f, 6.00808010f,  // column 6 (rows 6..11)
      23.81195147f, 33.64457162f, 29.33323432f, -0.00748064f, 6.63816656f,  // column 7 (rows 7..11)
      71.85128707f, 71.56090170f, -0.03103290f, 16.77905545f,  // column 8 (rows 8..11)
      82.30634518f, -0.06573714f, 19.98961531f,  // column 9 (rows 9..11)
      0.49999450f, -0.01797396f,  // column 10 (rows 10..11)
      5.06794969f,  // column 11 (rows 11..11)
    },
    // Bi-polar excitatory vectors (['1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '1.0', '-1.0', '1.0']), packed; presentation L uses row L of Z.
    .excitatory = {
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 1 (rows 1..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 2 (rows 2..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 3 (rows 3..11) one -1 RESTORED (OCR lost one of its seven -1)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 4 (rows 4..11) RESTORED: lost whole in the OCR
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 5 (rows 5..11) RESTORED: lost whole in the OCR
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, 1.0f,  // column 6 (rows 6..11)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f,  // column 7 (rows 7..11)
      1.0f, -1.0f, -1.0f, -1.0f,  // column 8 (rows 8..11)
      1.0f, -1.0f, -1.0f,  // column 9 (rows 9..11) RESTORED: lost whole in the OCR
      1.0f, -1.0f,  // column 10 (rows 10..11)
      1.0f,  // column 11 (rows 11..11)
    },
    .learning_rate = 4.0E-6f,  // MUY
    .alpha_max = 1.0f,      // ALPYMAX
};
// clang-format on

// clang-format off
inline constexpr RiccatiChannelData<6> kHeaveRiccati = {
    // A' (APZ): system matrix, column-major exactly as DATA fills it (each printed row of the
    // listing is a column). The diagonal is A'O (APZO) before alpha is added.
    .system_matrix = {
      -0.060606f, 0.139394f, 0.0000f, 0.0000f, 0.0000f, 0.000000f,  // column 1
      -0.567713f, -0.767713f, 0.0000f, 0.0000f, 0.0000f, 0.000000f,  // column 2
      0.000000f, 0.000000f, 0.0000f, 0.0000f, 0.0000f, 0.000000f,  // column 3
      0.000000f, 0.000000f, 1.0000f, 0.0000f, 0.0000f, 0.000000f,  // column 4
      0.000000f, 0.000000f, 0.0000f, 1.0000f, 0.0000f, 0.000000f,  // column 5
      -1.717157f, -2.282843f, 0.0000f, 0.0000f, 0.0000f, -62.831853f,  // column 6
    },
    // S = B R2^-1 B^T (BRBZVEC), packed lower triangle by columns.
    .control_weight = {
      2.948629f, 3.920000f, 0.0000f, 0.0000f, 1.717157f, 0.0000f,  // column 1 (rows 1..6)
      5.211371f, 0.0000f, 0.0000f, 2.282843f, 0.0000f,  // column 2 (rows 2..6)
      0.000000f, 0.0000f, 0.0000f, 0.0000f,  // column 3 (rows 3..6)
      0.000000f, 0.0000f, 0.0000f,  // column 4 (rows 4..6)
      1.000000f, 0.0000f,  // column 5 (rows 5..6)
      0.000000f,  // column 6 (rows 6..6)
    },
    // R1' (R1PZVEC), packed.
    .state_weight = {
      200.0000f, 200.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 1 (rows 1..6)
      200.0000f, 0.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 2 (rows 2..6)
      40.0000f, 0.0000f, 0.0000f, 0.0000f,  // column 3 (rows 3..6)
      400.0000f, 0.0000f, 0.0000f,  // column 4 (rows 4..6)
      40.0000f, 0.0000f,  // column 5 (rows 5..6)
      0.0000f,  // column 6 (rows 6..6)
    },
    // Initial Riccati solution P(alpha = 0) computed off-line (PZVEC), packed.
    .initial_solution = {
      910.190970f, -315.435226f, -1.160668f, -79.558688f, -844.169063f, -13.404542f,  // column 1 (rows 1..6)
      327.670260f, -60.259856f, -315.797740f, -198.948877f, -3.146942f,  // column 2 (rows 2..6)
      193.813146f, 269.544193f, 145.881379f, 2.202307f,  // column 3 (rows 3..6)
      1160.148818f, 888.175899f, 13.591950f,  // column 4 (rows 4..6)
      1946.358732f, 30.388540f,  // column 5 (rows 5..6)
      0.480397f,  // column 6 (rows 6..6)
    },
    // Bi-polar excitatory vectors (['1.0', '-1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '1.0', '-1.0', '1.0']), packed; presentation L uses row L of Z.
    .excitatory = {
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f,  // column 1 (rows 1..6)
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f,  // column 2 (rows 2..6)
      1.0f, -1.0f, -1.0f, -1.0f,  // column 3 (rows 3..6)
      1.0f, -1.0f, -1.0f,  // column 4 (rows 4..6)
      1.0f, -1.0f,  // column 5 (rows 5..6)
      1.0f,  // column 6 (rows 6..6)
    },
    .learning_rate = 1.0E-7f,  // MUZ
    .alpha_max = 0.2f,      // ALPZMAX
};
// clang-format on

// clang-format off
inline constexpr RiccatiChannelData<5> kYawRiccati = {
    // A' (APR): system matrix, column-major exactly as DATA fills it (each printed row of the
    // listing is a column). The diagonal is A'O (APRO) before alpha is added.
    .system_matrix = {
      -1.45728460E-004f, -1.69985373E-006f, -4.89593935E-004f, -2.79035083E-002f, 0.0f,  // column 1
      1.0f, 0.0f, 0.0f, 0.0f, 0.0f,  // column 2
      1.86874341E-001f, 2.17980102E-003f, -4.89593935E-004f, -2.79035083E-002f, 0.00000000E+000f,  // column 3
      0.0f, 0.0f, 0.0f, 0.0f, 0.0f,  // column 4
      5.21851607E-003f, 6.08715277E-005f, 1.75322913E-002f, 9.99220787E-001f, -1.0f,  // column 5
    },
    // S = B R2^-1 B^T (BRBRVEC), packed lower triangle by columns.
    .control_weight = {
      3.49492524E-002f, 4.07666539E-004f, 1.17416612E-001f, -5.21851607E-003f, 0.0f,  // column 1 (rows 1..5)
      4.75523782E-006f, 1.36960937E-003f, -6.08715277E-005f, 0.0f,  // column 2 (rows 2..5)
      3.94476555E-001f, -1.75322913E-002f, 0.0f,  // column 3 (rows 3..5)
      7.79212948E-004f, 0.0f,  // column 4 (rows 4..5)
      0.0f,  // column 5 (rows 5..5)
    },
    // R1' (R1PRVEC), packed.
    .state_weight = {
      7.79212948E-004f, 0.0f, 7.79212948E-004f, 0.0f, -2.79035083E-002f,  // column 1 (rows 1..5)
      0.00000000E+000f, 0.0f, 0.00000000E+000f, 0.0f,  // column 2 (rows 2..5)
      7.79212948E-004f, 0.0f, -2.79035083E-002f,  // column 3 (rows 3..5)
      2.00000000E+002f, 0.0f,  // column 4 (rows 4..5)
      9.99220787E-001f,  // column 5 (rows 5..5)
    },
    // Initial Riccati solution P(alpha = 0) computed off-line (PRVEC), packed.
    .initial_solution = {
      0.52254103f, 0.13331932f, 0.53598671f, -7.30258353f, -6.33348013f,  // column 1 (rows 1..5)
      5.01432503f, 1.07135777f, 6.89175648f, 5.57001008f,  // column 2 (rows 2..5)
      0.73962239f, -5.97893648f, -5.25519323f,  // column 3 (rows 3..5)
      323.73106725f, 186.47187109f,  // column 4 (rows 4..5)
      139.87165376f,  // column 5 (rows 5..5)
    },
    // Bi-polar excitatory vectors (['1.0', '-1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '-1.0', '1.0', '-1.0', '-1.0', '1.0', '-1.0', '1.0']), packed; presentation L uses row L of Z.
    .excitatory = {
      1.0f, -1.0f, -1.0f, -1.0f, -1.0f,  // column 1 (rows 1..5)
      1.0f, -1.0f, -1.0f, -1.0f,  // column 2 (rows 2..5)
      1.0f, -1.0f, -1.0f,  // column 3 (rows 3..5)
      1.0f, -1.0f,  // column 4 (rows 4..5)
      1.0f,  // column 5 (rows 5..5)
    },
    .learning_rate = 2.0E-6f,  // MUR
    .alpha_max = 1.0f,      // ALPRMAX
};
// clang-format on

// ALPX = X*Q2X(1)*X + XD*Q2X(2)*XD (NFILX), ALPY likewise (NFILY), ALPZ with Z, ZD (NFILZ).
inline constexpr AlphaWeights kSurgeAlphaWeights{0.0f, 0.6f};  // Q2X
inline constexpr AlphaWeights kSwayAlphaWeights{0.0f, 0.8f};   // Q2Y
inline constexpr AlphaWeights kHeaveAlphaWeights{1.0f, 2.0f};  // Q2Z
// ALPR = PSI*Q2R*PSI (NFILR): yaw angle only.
inline constexpr float kYawAlphaWeight = 120.0f;  // Q2R

// Number of excitatory-vector presentations per step in the seed (NFIL* loop DO L=1,3).
inline constexpr int kSeedPresentations = 3;

// ---------------------------------------------------------------------------------------------
// STATE4 filters
// ---------------------------------------------------------------------------------------------

// clang-format off
inline constexpr TiltChannelFilterData kSurgeFilter = {
    // A_v (AVX), column-major.
    .vestibular_matrix = {
      -0.3001182f, -0.3501544f, -0.0f, -0.0432552f, -0.0432552f, -0.0219541f,  // column 1
      -0.0408725f, -0.6256486f, -0.0f, -0.0373488f, -0.0373488f, -0.0382025f,  // column 2
      0.0000000f, 0.0000000f, 0.0f, -0.5000000f, 0.5000000f, -0.0000000f,  // column 3
      0.1789127f, -0.4325385f, 0.0f, -0.0147076f, 0.1852924f, 0.7463742f,  // column 4
      0.8455793f, 0.2341282f, -0.0f, 0.1852924f, -0.0147076f, 0.0797075f,  // column 5
      0.2873278f, -0.3474845f, 0.0f, -0.0806039f, -0.0806039f, -0.6884752f,  // column 6
    },
    // B_v (BVX), 6x2 column-major: column 1 drives with the tilt rate, column 2 with the
    // translational acceleration.
    .vestibular_input = {
      5.947141f, -12.514793f, 3.924000f, -21.314831f, 17.749601f, -12.961123f,  // column 1
      1.333333f, 1.333333f, -0.000000f, 0.200000f, -0.200000f, -1.333333f,  // column 2
    },
    .cross_weight = {-2625.631557f, -2610.203763f, -0.000000f, 5.558626f, 5.558626f, 2664.724680f},  // D_v^T Q C_v (DQCX), row 1 of K1 only
    .control_weight_inverse = {4.17714546E-005f, 1.00000000f},  // R2^-1 (R2IX)
};
inline constexpr TiltChannelFilterData kSwayFilter = {
    // A_v (AVY), column-major.
    .vestibular_matrix = {
      -0.3001182f, -0.3501544f, -0.0f, -0.0432552f, -0.0432552f, -0.0219541f,  // column 1
      -0.0408725f, -0.6256486f, -0.0f, -0.0373488f, -0.0373488f, -0.0382025f,  // column 2
      0.0000000f, 0.0000000f, 0.0f, -0.5000000f, 0.5000000f, -0.0000000f,  // column 3
      0.1789127f, -0.4325385f, 0.0f, -0.0147076f, 0.1852924f, 0.7463742f,  // column 4
      0.8455793f, 0.2341282f, -0.0f, 0.1852924f, -0.0147076f, 0.0797075f,  // column 5
      0.2873278f, -0.3474845f, 0.0f, -0.0806039f, -0.0806039f, -0.6884752f,  // column 6
    },
    // B_v (BVY), 6x2 column-major.
    .vestibular_input = {
      1.684826f, -16.777107f, -3.924000f, 17.749601f, -21.314831f, -8.698809f,  // column 1
      1.333333f, 1.333333f, -0.000000f, 0.200000f, -0.200000f, -1.333333f,  // column 2
    },
    .cross_weight = {2641.408443f, 2656.836237f, -0.000000f, 5.558626f, 5.558626f, -2602.315320f},  // DQCY
    .control_weight_inverse = {4.17714546E-005f, 1.00000000f},  // R2IY
};
inline constexpr HeaveFilterData kHeaveFilter = {
    // A_v (AVZ), column-major.
    .vestibular_matrix = {-0.060606f, 0.139394f, -0.567713f, -0.767713f},
    .vestibular_input = {1.717157f, 2.282843f},  // B_v (BVZ)
};
inline constexpr YawFilterData kYawFilter = {
    // A_v (AVR; nopt4.com's "AVY(3,3)" of the yaw mode), column-major.
    .vestibular_matrix = {
      -1.87020070E-001f, -2.18150087E-003f, -6.28318531E-001f,  // column 1
      1.00000000E+000f, 0.00000000E+000f, 0.00000000E+000f,  // column 2
      0.00000000E+000f, 0.00000000E+000f, -6.28318531E-001f,  // column 3
    },
    .vestibular_input = {-6.69716293E+000f, -7.81192456E-002f, -2.25000000E+001f},  // B_v (BVR)
    .cross_weight = {35.80986220f, 0.00000000f, 35.80986220f},  // D_v^T Q C_v (DQCR)
    .input_cross_weight = 1.28234623E+003f,  // D_v^T Q D_v (DQDR)
    .control_weight_inverse = 7.79212948E-004f,  // R2^-1 (R2IR)
};
// clang-format on

// ---------------------------------------------------------------------------------------------
// GAINOPT4 scaling (Table 5.1, nonlinear column) and the augmented turbulence cue
// ---------------------------------------------------------------------------------------------

inline constexpr InputScalingGains kInputScaling{
    .surge = {0.5f, -0.05f, 0.002f},           // GX4
    .sway = {0.4f, -0.035f, 0.001f},           // GY4
    .heave_in_air = {0.6f, -0.082f, 0.0038f},  // GZ40
    .heave_on_ground = {2.0f, -0.05f, 0.0f},   // GZ4S
    .roll = {0.3f, -0.3f, 0.1f},               // GP4
    .pitch = {0.3f, -0.3f, 0.1f},              // GQ4
    .yaw = {1.1f, -1.46f, 0.64f},              // GR4
    .accel_limit_in_air_mps2 = 10.0f,          // AMX40
    .accel_limit_on_ground_mps2 = 20.0f,       // AMX4S
    .rate_limit_radps = 1.0f,                  // BMX4
};

// Eq. (2.8) second-order form: G2D0, G2D1, G2N0, G2N1, G2N2 and the gain GT4 (K_G).
inline constexpr TurbulenceFilterParams kTurbulence{25.0f, 12.5f, 2.5f, 12.0f, 14.4f, 1.2f};

}  // namespace mcc::algo::nonlinear
