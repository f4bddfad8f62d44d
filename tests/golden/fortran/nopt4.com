C***** nopt4.com *****
C     MCC: written from the Section 7.5 variable listing, plus the
C     variables the printed routines use that Section 7 omits: the
C     alpha weights Q2X(2), Q2Y(2), Q2R, Q2Z(2) and the learning rates
C     MUX, MUY, MUR, MUZ (WINIT4 DATA lines).
C     MCC-ERRATUM: under implicit typing MU* and K1X..K3R would be
C     INTEGER; they are REAL (learning rates and feedback gains).
      REAL MUX, MUY, MUR, MUZ
      REAL K1X, K2X, K3X, K1Y, K2Y, K3Y, K1Z, K2Z, K3Z, K1R, K2R, K3R
C     Longitudinal Mode
C     MCC-ERRATUM: Section 7.5 and NFILX name the limit ALPMAX where
C     WINIT4 defines ALPXMAY (one variable, 1.0): ALPXMAY is used.
C     MCC-ERRATUM: K2X(2,3) as listed; K2Z needs 3 elements (STATE4
C     computes K2Z(3)), Section 7.5 prints K2Z(2).
      COMMON /NOPT4X/ ALPX, ALPXMAY, APX(11,11), APXO(11),
     x  BRBX(11,11), R1PX(11,11), R2IX(2), AVX(6,6), BVX(6,2),
     x  DQCX(6), K1X(2,6), K2X(2,3), K3X(2), ZX(11,11), PX(11,11),
     x  PXVEC(66), XX(9), XXO(9), Q2X(2), MUX
C     Lateral Mode
      COMMON /NOPT4Y/ ALPY, ALPYMAX, APY(11,11), APYO(11),
     x  BRBY(11,11), R1PY(11,11), R2IY(2), AVY(6,6), BVY(6,2),
     x  DQCY(6), K1Y(2,6), K2Y(2,3), K3Y(2), ZY(11,11), PY(11,11),
     x  PYVEC(66), XY(9), XYO(9), Q2Y(2), MUY
C     Yaw Mode
C     MCC-ERRATUM: Section 7.5 lists the yaw A_v as AVY(3,3), which
C     would clash with the lateral AVY(6,6); WINIT4 and STATE4 use AVR.
      COMMON /NOPT4R/ ALPR, ALPRMAX, APR(5,5), APRO(5),
     x  BRBR(5,5), R1PR(5,5), R2IR, AVR(3,3), BVR(3), DQCR(3), DQDR,
     x  K1R(3), K2R, K3R, ZR(5,5), PR(5,5), PRVEC(15), XR(4), XRO(4),
     x  Q2R, MUR
C     Heave Mode
      COMMON /NOPT4Z/ ALPZ, ALPZMAX, APZ(6,6), APZO(6),
     x  BRBZ(6,6), R1PZ(6,6), AVZ(2,2), BVZ(2),
     x  K1Z(2), K2Z(3), K3Z, ZZ(6,6), PZ(6,6), PZVEC(21),
     x  XZ(5), XZO(5), Q2Z(2), MUZ
C     Nonlinear Gains and Turbulence
      COMMON /NOPT4G/ GX4(3), GY4(3), GZ4(3), GP4(3), GQ4(3), GR4(3),
     x  AMX4, BMX4, GZ40(3), GZ4S(3), AMX40, AMX4S, GT4,
     x  G2D0, G2D1, G2N0, G2N1, G2N2
