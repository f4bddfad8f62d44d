C***** wopt3.com *****
C     MCC: written from the Section 7.3 variable listing: the optimal
C     filter coefficients (Eq. 3.1), the in-flight / on-ground scaling
C     polynomials and limits, and the turbulence gain.
      COMMON /WOPT3/
     x  R1N6, R1N5, R1N4, R1N3, R1N2, R1N1, R1N0,
     x  R2N6, R2N5, R2N4, R2N3, R2N2, R2N1, R2N0,
     x  R4N6, R4N5, R4N4, R4N3, R4N2, R4N1, R4N0,
     x  R1D5, R1D4, R1D3, R1D2, R1D1, R1D0,
     x  P1N6, P1N5, P1N4, P1N3, P1N2, P1N1, P1N0,
     x  P2N6, P2N5, P2N4, P2N3, P2N2, P2N1, P2N0,
     x  P4N6, P4N5, P4N4, P4N3, P4N2, P4N1, P4N0,
     x  P1D5, P1D4, P1D3, P1D2, P1D1, P1D0,
     x  Y1N4, Y1N3, Y1N2, Y1N1, Y1N0, Y1D3, Y1D2, Y1D1, Y1D0,
     x  H1N4, H1N3, H1N2, H1N1, H1N0, H1D3, H1D2, H1D1, H1D0,
     x  GX3(3), GY3(3), GZ3(3), GP3(3), GQ3(3), GR3(3), AMX3, BMX3,
     x  GZ30(3), GZ3S(3), AMX30, AMX3S, GT2
