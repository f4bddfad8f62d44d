C      OPTIMAL FILTERS (ALL IN INERTIAL FRAME) :
C
C      6TH ORDER PHIAD   TO PHISD
C      6TH ORDER A2 (2)  TO PHISD
C      6TH ORDER A2 (2)  TO AYSI
C      6TH ORDER THETAAD TO THETASD
C      6TH ORDER A2 (1)  TO THETASD
C      6TH ORDER A2 (1)  TO AXSI
C      4TH ORDER PSIA    TO PSIS
C      4TH ORDER A2 (3)  TO AZSI
C
C
C MCC-ERRATUM: the printed listing carries a stray leading 'C' on
C every line from SUBROUTINE OFIL3 to the end of block C1 (the
C declarations, the INCLUDEs and all of block C1); those lines are
C code and are restored here.  Genuine comment lines keep their C.
      SUBROUTINE OFIL3
C
      REAL B1 (8) ,C1 (8) ,D1 (8) ,E1 (8) ,F1 (6) ,G1 (6)
      REAL B2 (8) ,C2 (8) ,D2 (8) ,E2 (8) ,F2 (6) ,G2 (6)
C
      INCLUDE 'matrix1c.com'
C
      INCLUDE 'optint3.com'
C
      INCLUDE 'wopt3.com'
C
C
C***** BLOCK NO. C1 *****
C  FILTER FROM PHIAD TO PHISD:
C
      B1(1)=DT*(-R1D5*X1O(1)+X2O(1)+(R1N5-R1D5*R1N6)*BADNO(1))
      C1(1)=DT*(-R1D4*X1O(1)+X3O(1)+(R1N4-R1D4*R1N6)*BADNO(1))
      D1(1)=DT*(-R1D3*X1O(1)+X4O(1)+(R1N3-R1D3*R1N6)*BADNO(1))
      E1(1)=DT*(-R1D2*X1O(1)+X5O(1)+(R1N2-R1D2*R1N6)*BADNO(1))
      F1(1)=DT*(-R1D1*X1O(1)+X6O(1)+(R1N1-R1D1*R1N6)*BADNO(1))
      G1(1)=DT*(-R1D0*X1O(1)+(R1N0-R1D0*R1N6)*BADNO(1))
C
      B2(1)=DT*
     x    (-R1D5*(X1O(1)+B1(1))+X2O(1)+C1(1)+(R1N5-R1D5*R1N6)*BADN(1))
C MCC-ERRATUM: the listing prints 'C2 (1) =DT*' from column 1, where
C fixed-form FORTRAN would read a comment line; it is code (the
C second-stage C2 of block C1), so it starts in column 7 here.
      C2(1)=DT*
     x    (-R1D4*(X1O(1)+B1(1))+X3O(1)+D1(1)+(R1N4-R1D4*R1N6)*BADN(1))
      D2(1)=DT*
     x    (-R1D3*(X1O(1)+B1(1))+X4O(1)+E1(1)+(R1N3-R1D3*R1N6)*BADN(1))
      E2(1)=DT*
     x    (-R1D2*(X1O(1)+B1(1))+X5O(1)+F1(1)+(R1N2-R1D2*R1N6)*BADN(1))
      F2(1)=DT*
     x    (-R1D1*(X1O(1)+B1(1))+X6O(1)+G1(1)+(R1N1-R1D1*R1N6)*BADN(1))
      G2(1)=DT*
     x    (-R1D0*(X1O(1)+B1(1))+(R1N0-R1D0*R1N6)*BADN(1))
C
      XX1(1)=X1O(1)+0.5*(B1(1)+B2(1))
      X2(1)=X2O(1)+0.5*(C1(1)+C2(1))
      X3(1)=X3O(1)+0.5*(D1(1)+D2(1))
      X4(1)=X4O(1)+0.5*(E1(1)+E2(1))
      X5(1)=X5O(1)+0.5*(F1(1)+F2(1))
      X6(1)=X6O(1)+0.5*(G1(1)+G2(1))
C
C
C***** BLOCK NO. C2 *****
C FILTER FROM A2 (2) TO PHISD:
C
      B1(2)=DT*(-R1D5*X1O(2)+X2O(2)+(R2N5-R1D5*R2N6)*A2NO(2))
      C1(2)=DT*(-R1D4*X1O(2)+X3O(2)+(R2N4-R1D4*R2N6)*A2NO(2))
      D1(2)=DT*(-R1D3*X1O(2)+X4O(2)+(R2N3-R1D3*R2N6)*A2NO(2))
C MCC-ERRATUM: the first-stage lines E1, F1, G1 of block C2 print
C P2N6 where B1..D1 and the whole second stage use R2N6 (the
C lateral filter of Section 7.3); R2N6 is used.
      E1(2)=DT*(-R1D2*X1O(2)+X5O(2)+(R2N2-R1D2*R2N6)*A2NO(2))
      F1(2)=DT*(-R1D1*X1O(2)+X6O(2)+(R2N1-R1D1*R2N6)*A2NO(2))
      G1(2)=DT*(-R1D0*X1O(2)+(R2N0-R1D0*R2N6)*A2NO(2))

      B2(2)=DT*
     x    (-R1D5*(X1O(2)+B1(2))+X2O(2)+C1(2)+(R2N5-R1D5*R2N6)*A2N(2))
      C2(2)=DT*
     x    (-R1D4*(X1O(2)+B1(2))+X3O(2)+D1(2)+(R2N4-R1D4*R2N6)*A2N(2))
      D2(2)=DT*
     x    (-R1D3*(X1O(2)+B1(2))+X4O(2)+E1(2)+(R2N3-R1D3*R2N6)*A2N(2))
      E2(2)=DT*
     x    (-R1D2*(X1O(2)+B1(2))+X5O(2)+F1(2)+(R2N2-R1D2*R2N6)*A2N(2))
      F2(2)=DT*
     x    (-R1D1*(X1O(2)+B1(2))+X6O(2)+G1(2)+(R2N1-R1D1*R2N6)*A2N(2))
      G2(2)=DT*
     x    (-R1D0*(X1O(2)+B1(2))+(R2N0-R1D0*R2N6)*A2N(2))

      XX1(2)=X1O(2)+0.5*(B1(2)+B2(2))
      X2(2)=X2O(2)+0.5*(C1(2)+C2(2))
      X3(2)=X3O(2)+0.5*(D1(2)+D2(2))
      X4(2)=X4O(2)+0.5*(E1(2)+E2(2))
      X5(2)=X5O(2)+0.5*(F1(2)+F2(2))
      X6(2)=X6O(2)+0.5*(G1(2)+G2(2))
C
C***** BLOCK NO. C3 *****
C FILTER FROM A2 (2) TO AYSI:
C
      B1(3)=DT*(-R1D5*X1O(3)+X2O(3)+(R4N5-R1D5*R4N6)*A2NO(2))
      C1(3)=DT*(-R1D4*X1O(3)+X3O(3)+(R4N4-R1D4*R4N6)*A2NO(2))
      D1(3)=DT*(-R1D3*X1O(3)+X4O(3)+(R4N3-R1D3*R4N6)*A2NO(2))
C MCC-ERRATUM: the first-stage lines E1, F1, G1 of block C3 print
C P4N6 where B1..D1 and the whole second stage use R4N6 (the
C lateral filter of Section 7.3); R4N6 is used.
      E1(3)=DT*(-R1D2*X1O(3)+X5O(3)+(R4N2-R1D2*R4N6)*A2NO(2))
      F1(3)=DT*(-R1D1*X1O(3)+X6O(3)+(R4N1-R1D1*R4N6)*A2NO(2))
      G1(3)=DT*(-R1D0*X1O(3)+(R4N0-R1D0*R4N6)*A2NO(2))

      B2(3)=DT*
     x    (-R1D5*(X1O(3)+B1(3))+X2O(3)+C1(3)+(R4N5-R1D5*R4N6)*A2N(2))
      C2(3)=DT*
     x    (-R1D4*(X1O(3)+B1(3))+X3O(3)+D1(3)+(R4N4-R1D4*R4N6)*A2N(2))
      D2(3)=DT*
     x    (-R1D3*(X1O(3)+B1(3))+X4O(3)+E1(3)+(R4N3-R1D3*R4N6)*A2N(2))
      E2(3)=DT*
     x    (-R1D2*(X1O(3)+B1(3))+X5O(3)+F1(3)+(R4N2-R1D2*R4N6)*A2N(2))
      F2(3)=DT*
     x    (-R1D1*(X1O(3)+B1(3))+X6O(3)+G1(3)+(R4N1-R1D1*R4N6)*A2N(2))
      G2(3)=DT*
     x    (-R1D0*(X1O(3)+B1(3))+(R4N0-R1D0*R4N6)*A2N(2))

      XX1(3)=X1O(3)+0.5*(B1(3)+B2(3))
      X2(3)=X2O(3)+0.5*(C1(3)+C2(3))
      X3(3)=X3O(3)+0.5*(D1(3)+D2(3))
      X4(3)=X4O(3)+0.5*(E1(3)+E2(3))
      X5(3)=X5O(3)+0.5*(F1(3)+F2(3))
      X6(3)=X6O(3)+0.5*(G1(3)+G2(3))
C
C***** BLOCK NO. C4 *****
C FILTER FROM THETAAD TO THETASD:
C
      B1(4)=DT*(-P1D5*X1O(4)+X2O(4)+(P1N5-P1D5*P1N6)*BADNO(2))
      C1(4)=DT*(-P1D4*X1O(4)+X3O(4)+(P1N4-P1D4*P1N6)*BADNO(2))
      D1(4)=DT*(-P1D3*X1O(4)+X4O(4)+(P1N3-P1D3*P1N6)*BADNO(2))
      E1(4)=DT*(-P1D2*X1O(4)+X5O(4)+(P1N2-P1D2*P1N6)*BADNO(2))
      F1(4)=DT*(-P1D1*X1O(4)+X6O(4)+(P1N1-P1D1*P1N6)*BADNO(2))
      G1(4)=DT*(-P1D0*X1O(4)+(P1N0-P1D0*P1N6)*BADNO(2))

      B2(4)=DT*
     x    (-P1D5*(X1O(4)+B1(4))+X2O(4)+C1(4)+(P1N5-P1D5*P1N6)*BADN(2))
      C2(4)=DT*
     x    (-P1D4*(X1O(4)+B1(4))+X3O(4)+D1(4)+(P1N4-P1D4*P1N6)*BADN(2))
      D2(4)=DT*
     x    (-P1D3*(X1O(4)+B1(4))+X4O(4)+E1(4)+(P1N3-P1D3*P1N6)*BADN(2))
      E2(4)=DT*
     x    (-P1D2*(X1O(4)+B1(4))+X5O(4)+F1(4)+(P1N2-P1D2*P1N6)*BADN(2))
      F2(4)=DT*
     x    (-P1D1*(X1O(4)+B1(4))+X6O(4)+G1(4)+(P1N1-P1D1*P1N6)*BADN(2))
      G2(4)=DT*
     x    (-P1D0*(X1O(4)+B1(4))+(P1N0-P1D0*P1N6)*BADN(2))

      XX1(4)=X1O(4)+0.5*(B1(4)+B2(4))
      X2(4)=X2O(4)+0.5*(C1(4)+C2(4))
      X3(4)=X3O(4)+0.5*(D1(4)+D2(4))
      X4(4)=X4O(4)+0.5*(E1(4)+E2(4))
      X5(4)=X5O(4)+0.5*(F1(4)+F2(4))
      X6(4)=X6O(4)+0.5*(G1(4)+G2(4))
C
C***** BLOCK NO. C5 *****
C FILTER FROM A2(1) TO THETASD:
C
      B1(5)=DT*(-P1D5*X1O(5)+X2O(5)+(P2N5-P1D5*P2N6)*A2NO(1))
      C1(5)=DT*(-P1D4*X1O(5)+X3O(5)+(P2N4-P1D4*P2N6)*A2NO(1))
      D1(5)=DT*(-P1D3*X1O(5)+X4O(5)+(P2N3-P1D3*P2N6)*A2NO(1))
      E1(5)=DT*(-P1D2*X1O(5)+X5O(5)+(P2N2-P1D2*P2N6)*A2NO(1))
      F1(5)=DT*(-P1D1*X1O(5)+X6O(5)+(P2N1-P1D1*P2N6)*A2NO(1))
      G1(5)=DT*(-P1D0*X1O(5)+(P2N0-P1D0*P2N6)*A2NO(1))

      B2(5)=DT*
     x    (-P1D5*(X1O(5)+B1(5))+X2O(5)+C1(5)+(P2N5-P1D5*P2N6)*A2N(1))
      C2(5)=DT*
     x    (-P1D4*(X1O(5)+B1(5))+X3O(5)+D1(5)+(P2N4-P1D4*P2N6)*A2N(1))
      D2(5)=DT*
     x    (-P1D3*(X1O(5)+B1(5))+X4O(5)+E1(5)+(P2N3-P1D3*P2N6)*A2N(1))
      E2(5)=DT*
     x    (-P1D2*(X1O(5)+B1(5))+X5O(5)+F1(5)+(P2N2-P1D2*P2N6)*A2N(1))
      F2(5)=DT*
     x    (-P1D1*(X1O(5)+B1(5))+X6O(5)+G1(5)+(P2N1-P1D1*P2N6)*A2N(1))
      G2(5)=DT*
     x    (-P1D0*(X1O(5)+B1(5))+(P2N0-P1D0*P2N6)*A2N(1))

      XX1(5)=X1O(5)+0.5*(B1(5)+B2(5))
      X2(5)=X2O(5)+0.5*(C1(5)+C2(5))
      X3(5)=X3O(5)+0.5*(D1(5)+D2(5))
      X4(5)=X4O(5)+0.5*(E1(5)+E2(5))
      X5(5)=X5O(5)+0.5*(F1(5)+F2(5))
      X6(5)=X6O(5)+0.5*(G1(5)+G2(5))
C
C***** BLOCK NO. C6 *****
C FILTER FROM A2(1) TO AXSI:
C
      B1(6)=DT*(-P1D5*X1O(6)+X2O(6)+(P4N5-P1D5*P4N6)*A2NO(1))
      C1(6)=DT*(-P1D4*X1O(6)+X3O(6)+(P4N4-P1D4*P4N6)*A2NO(1))
      D1(6)=DT*(-P1D3*X1O(6)+X4O(6)+(P4N3-P1D3*P4N6)*A2NO(1))
      E1(6)=DT*(-P1D2*X1O(6)+X5O(6)+(P4N2-P1D2*P4N6)*A2NO(1))
      F1(6)=DT*(-P1D1*X1O(6)+X6O(6)+(P4N1-P1D1*P4N6)*A2NO(1))
      G1(6)=DT*(-P1D0*X1O(6)+(P4N0-P1D0*P4N6)*A2NO(1))

      B2(6)=DT*
     x    (-P1D5*(X1O(6)+B1(6))+X2O(6)+C1(6)+(P4N5-P1D5*P4N6)*A2N(1))
      C2(6)=DT*
     x    (-P1D4*(X1O(6)+B1(6))+X3O(6)+D1(6)+(P4N4-P1D4*P4N6)*A2N(1))
      D2(6)=DT*
     x    (-P1D3*(X1O(6)+B1(6))+X4O(6)+E1(6)+(P4N3-P1D3*P4N6)*A2N(1))
      E2(6)=DT*
     x    (-P1D2*(X1O(6)+B1(6))+X5O(6)+F1(6)+(P4N2-P1D2*P4N6)*A2N(1))
      F2(6)=DT*
     x    (-P1D1*(X1O(6)+B1(6))+X6O(6)+G1(6)+(P4N1-P1D1*P4N6)*A2N(1))
      G2(6)=DT*
     x    (-P1D0*(X1O(6)+B1(6))+(P4N0-P1D0*P4N6)*A2N(1))

      XX1(6)=X1O(6)+0.5*(B1(6)+B2(6))
      X2(6)=X2O(6)+0.5*(C1(6)+C2(6))
      X3(6)=X3O(6)+0.5*(D1(6)+D2(6))
      X4(6)=X4O(6)+0.5*(E1(6)+E2(6))
      X5(6)=X5O(6)+0.5*(F1(6)+F2(6))
      X6(6)=X6O(6)+0.5*(G1(6)+G2(6))
C
C***** BLOCK NO. C7 *****
C FILTER FROM PSIAD2 TO PSISD2:
C
      B1(7)=DT*(-Y1D3*X1O(7)+X2O(7)+(Y1N3-Y1D3*Y1N4)*BADNO(3))
      C1(7)=DT*(-Y1D2*X1O(7)+X3O(7)+(Y1N2-Y1D2*Y1N4)*BADNO(3))
      D1(7)=DT*(-Y1D1*X1O(7)+X4O(7)+(Y1N1-Y1D1*Y1N4)*BADNO(3))
      E1(7)=DT*(-Y1D0*X1O(7)+(Y1N0-Y1D0*Y1N4)*BADNO(3))

      B2(7)=DT*
     x    (-Y1D3*(X1O(7)+B1(7))+X2O(7)+C1(7)+(Y1N3-Y1D3*Y1N4)*BADN(3))
      C2(7)=DT*
     x    (-Y1D2*(X1O(7)+B1(7))+X3O(7)+D1(7)+(Y1N2-Y1D2*Y1N4)*BADN(3))
      D2(7)=DT*
     x    (-Y1D1*(X1O(7)+B1(7))+X4O(7)+E1(7)+(Y1N1-Y1D1*Y1N4)*BADN(3))
      E2(7)=DT*
     x    (-Y1D0*(X1O(7)+B1(7))+(Y1N0-Y1D0*Y1N4)*BADN(3))

      XX1(7)=X1O(7)+0.5*(B1(7)+B2(7))
      X2(7)=X2O(7)+0.5*(C1(7)+C2(7))
      X3(7)=X3O(7)+0.5*(D1(7)+D2(7))
      X4(7)=X4O(7)+0.5*(E1(7)+E2(7))
C
C***** BLOCK NO. C8 *****
C   FILTER FROM A2(3) TO AZSI:
C
      B1(8)=DT*(-H1D3*X1O(8)+X2O(8)+(H1N3-H1D3*H1N4)*A2NO(3))
      C1(8)=DT*(-H1D2*X1O(8)+X3O(8)+(H1N2-H1D2*H1N4)*A2NO(3))
      D1(8)=DT*(-H1D1*X1O(8)+X4O(8)+(H1N1-H1D1*H1N4)*A2NO(3))
      E1(8)=DT*(-H1D0*X1O(8)+(H1N0-H1D0*H1N4)*A2NO(3))

      B2(8)=DT*
     x    (-H1D3*(X1O(8)+B1(8))+X2O(8)+C1(8)+(H1N3-H1D3*H1N4)*A2N(3))
      C2(8)=DT*
     x    (-H1D2*(X1O(8)+B1(8))+X3O(8)+D1(8)+(H1N2-H1D2*H1N4)*A2N(3))
      D2(8)=DT*
     x    (-H1D1*(X1O(8)+B1(8))+X4O(8)+E1(8)+(H1N1-H1D1*H1N4)*A2N(3))
      E2(8)=DT*
     x    (-H1D0*(X1O(8)+B1(8))+(H1N0-H1D0*H1N4)*A2N(3))

      XX1(8)=X1O(8)+0.5*(B1(8)+B2(8))
      X2(8)=X2O(8)+0.5*(C1(8)+C2(8))
      X3(8)=X3O(8)+0.5*(D1(8)+D2(8))
      X4(8)=X4O(8)+0.5*(E1(8)+E2(8))
C
C   COMPUTE STATE VARIABLES TO OBTAIN:
C   SIMULATOR TRANS ACCEL
C   SIMULATOR ANGULAR VEL (TILT AND PURE)
C
      BSDT(1)=XX1(2)+R2N6*A2N(2)
      BSDT(2)=XX1(5)+P2N6*A2N(1)
      BSDR(1)=XX1(1)+R1N6*BADN(1)
      BSDR(2)=XX1(4)+P1N6*BADN(2)
      BSDR(3)=XX1(7)+Y1N4*BADN(3)
      ASI(1)=XX1(6)+P4N6*A2N(1)
      ASI(2)=XX1(3)+R4N6*A2N(2)
      ASI(3)=XX1(8)+H1N4*A2N(3)
C
C   UPDATE ALL THE DUMMY VARIABLES:
C
      DO I=1,8
      X1O(I)=XX1(I)
      X2O(I)=X2(I)
      X3O(I)=X3(I)
      X4O(I)=X4(I)
      END DO
C
      DO I=1,6
      X5O(I)=X5(I)
      X6O(I)=X6(I)
      END DO
C
      DO IJ=1,3
      A2NO(IJ)=A2N(IJ)
      BADNO(IJ)=BADN(IJ)
      END DO

      RETURN
      END
