C***** optint3.com *****
C     MCC: written from the Section 7.2 variable listing.
C       DT                  Time Step (Sec)
C       XX1..X6, X1O..X6O   Filter State Variables 1-6 (Current, Prior)
C       ACA(3), ACAO(3)     Aircraft Body Acceleration Vector (m/s/s)
C       BETAA(3)            Aircraft Euler Angle Vector (rad)
C       BETAAD(3)           Aircraft Euler Rate Vector (rad/sec)
C       A2(3)               Aircraft Inertial Acceleration Vector
C       A2N(3), A2NO(3)     Scaled Aircraft Inertial Acceleration
C       BADN(3), BADNO(3)   Scaled Aircraft Euler Rate Vector
C       ASI, ASIO           Desired Platform Acceleration Cue (m/s/s)
C       VSI, VSIO           Desired Platform Velocity (m/s)
C       SSIU, SSI1, SSIO    Desired Platform Displacement (m)
C       WAA(3)              Aircraft Body Velocity Vector (rad/sec)
C       BSDT, BSDTO, BSDTL  Platform Tilt Cue (Current, Prior, Limited)
C       BETAS1(3)           Desired Platform Angular Position (rad)
C       BDLIM               Platform Tilt Cue Limit (rad/sec)
C       BSDR(3), BSDRO(3)   Platform Rotational Cue (rad/sec)
C       BETASR, BETASRO     Platform Rotational Angle
C       BETAST, BETASTO     Platform Tilt Angle (rad)
C       BETASTL, BETASTLO   Platform Tilt Angle with Limit (rad)
C       DIF(2)              Difference between Current and Limited Tilt
C       XH(2), XHO(2)       Trim Filter State Variables
C       T1N1,T1D0,T2N1,T2D0 Trim Filter Coefficients (Section 7 prints
C                           T1DO/T2DO; WINIT2 and WTRIM3 use T1D0/T2D0)
C       XT, XTO, XT2, XT2O  Augmented Turbulence Filter State Variables
C       ACZT                Augmented Turbulence Acceleration
C       WGUST, WGUSTO       Z-Axis Gust Velocity (m/sec)
C       G1D0, G1D1          Augmented Turbulence Filter Denominator
C       G1N0, G1N1, G1N2    Augmented Turbulence Filter Numerator
C     MCC-ERRATUM: ACAO has 3 elements (Section 7.2 and the issue);
C     WINIT2's DATA ACAO/2*0.0/ is adapted to 3*0.0 accordingly.
      COMMON /OPTINT3/ DT,
     x  XX1(8), X1O(8), X2(8), X2O(8), X3(8), X3O(8), X4(8), X4O(8),
     x  X5(6), X5O(6), X6(6), X6O(6),
     x  ACA(3), ACAO(3), BETAA(3), BETAAD(3), A2(3),
     x  A2N(3), A2NO(3), BADN(3), BADNO(3),
     x  ASI(3), ASIO(3), VSI(3), VSIO(3),
     x  SSIU(3), SSI1(3), SSIO(3), WAA(3),
     x  BSDT(2), BSDTO(2), BSDTL(2), BETAS1(3), BDLIM,
     x  BSDR(3), BSDRO(3), BETASR(3), BETASRO(3),
     x  BETAST(2), BETASTO(2), BETASTL(2), BETASTLO(2), DIF(2),
     x  XH(2), XHO(2), T1N1, T1D0, T2N1, T2D0,
     x  XT, XTO, XT2, XT2O, ACZT, WGUST, WGUSTO,
     x  G1D0, G1D1, G1N0, G1N1, G1N2
