C
C   NONLINEAR STATE SPACE FILTERS (ALL IN INERTIAL FRAME) :
C
      SUBROUTINE STATE4

      INCLUDE 'optint3.com'

      INCLUDE 'nopt4.com'

      REAL ABK1X(6,6),BK2X(6,3),BK3X(6),XXI1(9),XXI2(9)
      REAL ABK1Y(6,6),BK2Y(6,3),BK3Y(6),XYI1(9),XYI2(9)
      REAL XZI1(5),XZI2(5),XRI1(4),XRI2(4)

C
C   ROLL AND PITCH UNITY GAIN FILTERS
C
      BSDR(1)=BADNO(1)
      BSDR(2)=BADNO(2)

C
C   9TH ORDER SURGE/PITCH STATE SPACE FILTER
C
      DO I=1,6
      DO J=1,6
      K1X(1,J)=R2IX(1)*
     x    (BVX(1,1)*PX(1,J)+BVX(2,1)*PX(2,J)+BVX(3,1)*PX(3,J)
     x    +BVX(4,1)*PX(4,J)+BVX(5,1)*PX(5,J)+BVX(6,1)*PX(6,J)
     x    +DQCX(J))

      K1X(2,J)=R2IX(2)*
     x    (BVX(1,2)*PX(1,J)+BVX(2,2)*PX(2,J)+BVX(3,2)*PX(3,J)
     x    +BVX(4,2)*PX(4,J)+BVX(5,2)*PX(5,J)+BVX(6,2)*PX(6,J)
     x    +PX(9,J))

      ABK1X(I,J)=
     x    AVX(I,J)-BVX(I,1)*K1X(1,J)-BVX(I,2)*K1X(2,J)
      END DO
      END DO

      DO I=1,6
      DO J=1,3
      K2X(1,J)=R2IX(1)*
     x    (BVX(1,1)*PX(1,J+6)+BVX(2,1)*PX(2,J+6)+BVX(3,1)*PX(3,J+6)
     x    +BVX(4,1)*PX(4,J+6)+BVX(5,1)*PX(5,J+6)+BVX(6,1)*PX(6,J+6))

      K2X(2,J)=R2IX(2)*
     x    (BVX(1,2)*PX(1,J+6)+BVX(2,2)*PX(2,J+6)+BVX(3,2)*PX(3,J+6)
     x    +BVX(4,2)*PX(4,J+6)+BVX(5,2)*PX(5,J+6)+BVX(6,2)*PX(6,J+6)
     x    +PX(9,J+6))

      BK2X(I,J)=BVX(I,1)*K2X(1,J)+BVX(I,2)*K2X(2,J)
      END DO
      END DO

C MCC-ERRATUM: the OCR closes the parenthesis of K3X(1) one line early
C (')' after PX(3,11) and again after PX(6,11)); the first ')' is
C dropped, as in K3X(2), K3Y(1) and K3Y(2).
      K3X(1)=R2IX(1)*
     x    (BVX(1,1)*PX(1,11)+BVX(2,1)*PX(2,11)+BVX(3,1)*PX(3,11)
     x    +BVX(4,1)*PX(4,11)+BVX(5,1)*PX(5,11)+BVX(6,1)*PX(6,11))

      K3X(2)=R2IX(2)*
     x    (BVX(1,2)*PX(1,11)+BVX(2,2)*PX(2,11)+BVX(3,2)*PX(3,11)
     x    +BVX(4,2)*PX(4,11)+BVX(5,2)*PX(5,11)+BVX(6,2)*PX(6,11)
     x    +PX(9,11))

      DO I=1,6
      BK3X(I)=BVX(I,1)*K3X(1)+BVX(I,2)*(1.0+K3X(2))
      END DO

      DO I=1,6
      XXI1(I)=DT*
     x    (ABK1X(I,1)*XXO(1)+ABK1X(I,2)*XXO(2)+ABK1X(I,3)*XXO(3)
     x    +ABK1X(I,4)*XXO(4)+ABK1X(I,5)*XXO(5)+ABK1X(I,6)*XXO(6)
     x    -BK2X(I,1)*XXO(7)-BK2X(I,2)*XXO(8)-BK2X(I,3)*XXO(9)
     x    -BK3X(I)*A2NO(1))
      END DO
      XXI1(7)=DT*XXO(8)
      XXI1(8)=DT*XXO(9)
      XXI1(9)=DT*
     x    (-K1X(2,1)*XXO(1)-K1X(2,2)*XXO(2)-K1X(2,3)*XXO(3)
     x    -K1X(2,4)*XXO(4)-K1X(2,5)*XXO(5)-K1X(2,6)*XXO(6)
     x    -K2X(2,1)*XXO(7)-K2X(2,2)*XXO(8)-K2X(2,3)*XXO(9)
     x    -K3X(2)*A2NO(1))

      DO I=1,6
      XXI2(I)=DT*
     x    (ABK1X(I,1)*(XXO(1)+XXI1(1))+ABK1X(I,2)*(XXO(2)+XXI1(2))
     x    +ABK1X(I,3)*(XXO(3)+XXI1(3))+ABK1X(I,4)*(XXO(4)+XXI1(4))
     x    +ABK1X(I,5)*(XXO(5)+XXI1(5))+ABK1X(I,6)*(XXO(6)+XXI1(6))
     x    -BK2X(I,1)*(XXO(7)+XXI1(7))-BK2X(I,2)*(XXO(8)+XXI1(8))
     x    -BK2X(I,3)*(XXO(9)+XXI1(9))-BK3X(I)*A2N(1))
      END DO
      XXI2(7)=DT*(XXO(8)+XXI1(8))
      XXI2(8)=DT*(XXO(9)+XXI1(9))
      XXI2(9)=DT*(-K1X(2,1)*(XXO(1)+XXI1(1))
     x    -K1X(2,2)*(XXO(2)+XXI1(2))-K1X(2,3)*(XXO(3)+XXI1(3))
     x    -K1X(2,4)*(XXO(4)+XXI1(4))-K1X(2,5)*(XXO(5)+XXI1(5))
     x    -K1X(2,6)*(XXO(6)+XXI1(6))-K2X(2,1)*(XXO(7)+XXI1(7))
     x    -K2X(2,2)*(XXO(8)+XXI1(8))-K2X(2,3)*(XXO(9)+XXI1(9))
     x    -K3X(2)*A2N(1))

      DO I=1,9
      XX(I)=XXO(I)+0.5*(XXI1(I)+XXI2(I))
      END DO

C
C
C
C     9TH ORDER SWAY/ROLL STATE SPACE FILTER

      DO I=1,6
      DO J=1,6
      K1Y(1,J)=R2IY(1)*
     x    (BVY(1,1)*PY(1,J)+BVY(2,1)*PY(2,J)+BVY(3,1)*PY(3,J)
     x    +BVY(4,1)*PY(4,J)+BVY(5,1)*PY(5,J)+BVY(6,1)*PY(6,J)
     x    +DQCY(J))

      K1Y(2,J)=R2IY(2)*
     x    (BVY(1,2)*PY(1,J)+BVY(2,2)*PY(2,J)+BVY(3,2)*PY(3,J)
     x    +BVY(4,2)*PY(4,J)+BVY(5,2)*PY(5,J)+BVY(6,2)*PY(6,J)
     x    +PY (9, J) )

      ABK1Y (I, J) =
     x    AVY (I, J) -BVY (I, 1) *K1Y (1, J) -BVY (I, 2) *K1Y (2, J)
      END DO
      END DO

      DO I=1, 6
      DO J=1, 3
      K2Y (1, J) =R2IY (1) *
     x    (BVY(1,1)*PY(1,J+6)+BVY(2,1)*PY(2,J+6)+BVY(3,1)*PY(3,J+6)
     x    +BVY(4,1)*PY(4,J+6)+BVY(5,1)*PY(5,J+6)+BVY(6,1)*PY(6,J+6))

      K2Y (2, J) =R2IY (2) *
     x    (BVY(1,2)*PY(1,J+6)+BVY(2,2)*PY(2,J+6)+BVY(3,2)*PY(3,J+6)
     x    +BVY(4,2)*PY(4,J+6)+BVY(5,2)*PY(5,J+6)+BVY(6,2)*PY(6,J+6)
     x    +PY (9, J+6) )

      BK2Y (I, J) =BVY (I, 1) *K2Y (1, J) +BVY (I, 2) *K2Y (2, J)
      END DO
      END DO

      K3Y (1) =R2IY (1) *
     x    (BVY(1,1)*PY(1,11)+BVY(2,1)*PY(2,11)+BVY(3,1)*PY(3,11)
     x    +BVY(4,1)*PY(4,11)+BVY(5,1)*PY(5,11)+BVY(6,1)*PY(6,11))

      K3Y (2) =R2IY (2) *
     x    (BVY(1,2)*PY(1,11)+BVY(2,2)*PY(2,11)+BVY(3,2)*PY(3,11)
     x    +BVY(4,2)*PY(4,11)+BVY(5,2)*PY(5,11)+BVY(6,2)*PY(6,11)
     x    +PY (9, 11) )

      DO I=1, 6
      BK3Y (I) =BVY (I, 1) *K3Y (1) +BVY (I, 2) * (1.0+K3Y (2) )
      END DO

      DO I=1, 6
      XYI1 (I) =DT*
     x    (ABK1Y(I,1)*XYO(1)+ABK1Y(I,2)*XYO(2)+ABK1Y(I,3)*XYO(3)
     x    +ABK1Y(I,4)*XYO(4)+ABK1Y(I,5)*XYO(5)+ABK1Y(I,6)*XYO(6)
     x    -BK2Y(I,1)*XYO(7)-BK2Y(I,2)*XYO(8)-BK2Y(I,3)*XYO(9)
     x    -BK3Y (I) *A2NO (2) )
      END DO
      XYI1 (7) =DT*XYO (8)
      XYI1 (8) =DT*XYO (9)
      XYI1 (9) =DT*
     x    (-K1Y(2,1)*XYO(1)-K1Y(2,2)*XYO(2)-K1Y(2,3)*XYO(3)
     x    -K1Y (2, 4) *XYO (4) -K1Y (2, 5) *XYO (5) -K1Y (2, 6) *XYO (6)
     x    -K2Y (2, 1) *XYO (7) -K2Y (2, 2) *XYO (8) -K2Y (2, 3) *XYO (9)
     x    -K3Y (2) *A2NO (2) )

      DO I=1, 6
      XYI2 (I) =DT*
     x    (ABK1Y(I,1)*(XYO(1)+XYI1(1))+ABK1Y(I,2)*(XYO(2)+XYI1(2))
     x    +ABK1Y(I,3)*(XYO(3)+XYI1(3))+ABK1Y(I,4)*(XYO(4)+XYI1(4))
     x    +ABK1Y(I,5)*(XYO(5)+XYI1(5))+ABK1Y(I,6)*(XYO(6)+XYI1(6))
     x    -BK2Y(I,1)*(XYO(7)+XYI1(7))-BK2Y(I,2)*(XYO(8)+XYI1(8))
     x    -BK2Y(I,3)*(XYO(9)+XYI1(9))-BK3Y(I)*A2N(2))
      END DO
      XYI2(7)=DT*(XYO(8)+XYI1(8))
      XYI2(8)=DT*(XYO(9)+XYI1(9))
      XYI2(9)=DT*(-K1Y(2,1)*(XYO(1)+XYI1(1))
     x    -K1Y(2,2)*(XYO(2)+XYI1(2))-K1Y(2,3)*(XYO(3)+XYI1(3))
     x    -K1Y(2,4)*(XYO(4)+XYI1(4))-K1Y(2,5)*(XYO(5)+XYI1(5))
     x    -K1Y(2,6)*(XYO(6)+XYI1(6))-K2Y(2,1)*(XYO(7)+XYI1(7))
     x    -K2Y(2,2)*(XYO(8)+XYI1(8))-K2Y(2,3)*(XYO(9)+XYI1(9))
     x    -K3Y(2)*A2N(2))



      DO I=1,9
      XY(I)=XYO(I)+0.5*(XYI1(I)+XYI2(I))
      END DO


C
C
C

C     5TH ORDER HEAVE STATE SPACE FILTER


      K1Z(1)=BVZ(1)*PZ(1,1)+BVZ(2)*PZ(2,1)+PZ(5,1)
      K1Z(2)=BVZ(1)*PZ(1,2)+BVZ(2)*PZ(2,2)+PZ(5,2)
      K2Z(1)=BVZ(1)*PZ(1,3)+BVZ(2)*PZ(2,3)+PZ(5,3)
      K2Z(2)=BVZ(1)*PZ(1,4)+BVZ(2)*PZ(2,4)+PZ(5,4)
      K2Z(3)=BVZ(1)*PZ(1,5)+BVZ(2)*PZ(2,5)+PZ(5,5)
      K3Z=BVZ(1)*PZ(1,6)+BVZ(2)*PZ(2,6)+PZ(5,6)



      DO I=1,2
      XZI1(I)=DT*
     x    ((AVZ(I,1)-BVZ(I)*K1Z(1))*XZO(1)
     x    +(AVZ(I,2)-BVZ(I)*K1Z(2))*XZO(2)
     x    -BVZ(I)*(K2Z(1)*XZO(3)+K2Z(2)*XZO(4)+K2Z(3)*XZO(5))
     x    -BVZ(I)*(1+K3Z)*A2NO(3))



      END DO
      XZI1(3)=DT*XZO(4)
      XZI1(4)=DT*XZO(5)
      XZI1(5)=DT*(-K1Z(1)*XZO(1)-K1Z(2)*XZO(2)-K2Z(1)*XZO(3)
     x    -K2Z(2)*XZO(4)-K2Z(3)*XZO(5)-K3Z*A2NO(3))



      DO I=1,2
      XZI2(I)=DT*
     x    ((AVZ(I,1)-BVZ(I)*K1Z(1))*(XZO(1)+XZI1(1))
     x    +(AVZ(I,2)-BVZ(I)*K1Z(2))*(XZO(2)+XZI1(2))
     x    -BVZ(I)*(K2Z(1)*(XZO(3)+XZI1(3))+K2Z(2)*(XZO(4)+XZI1(4))
     x    +K2Z(3)*(XZO(5)+XZI1(5)))
     x    -BVZ(I)*(1+K3Z)*A2N(3))



      END DO
      XZI2(3)=DT*(XZO(4)+XZI1(4))
      XZI2(4)=DT*(XZO(5)+XZI1(5))
      XZI2(5)=DT*(-K1Z(1)*(XZO(1)+XZI1(1))
     x    -K1Z(2)*(XZO(2)+XZI1(2))
     x    -K2Z(1)*(XZO(3)+XZI1(3))
     x    -K2Z(2)*(XZO(4)+XZI1(4))
     x    -K2Z(3)*(XZO(5)+XZI1(5))-K3Z*A2N(3))



      DO I=1,5
      XZ(I)=XZO(I)+0.5*(XZI1(I)+XZI2(I))
      END DO


C


C      4TH ORDER YAW STATE SPACE FILTER
C
      DO I=1,3
      K1R(I)=R2IR*
     X    (BVR(1)*PR(1,I)+BVR(2)*PR(2,I)+BVR(3)*PR(3,I)+PR(4,I)+DQCR(I))
      END DO
      K2R=R2IR*
     X    (BVR(1)*PR(1,4)+BVR(2)*PR(2,4)+BVR(3)*PR(3,4)+PR(4,4))
      K3R=R2IR*
     X    (BVR(1)*PR(1,5)+BVR(2)*PR(2,5)+BVR(3)*PR(3,5)+PR(4,5)-DQDR)

      DO I=1,3
      XRI1(I)=DT*
     X    ((AVR(I,1)-BVR(I)*K1R(1))*XRO(1)
     X    +(AVR(I,2)-BVR(I)*K1R(2))*XRO(2)
     X    +(AVR(I,3)-BVR(I)*K1R(3))*XRO(3)
     X    -BVR(I)*K2R*XRO(4)
     X    -BVR(I)*(1+K3R)*BADNO(3))
      END DO
      XRI1(4)=DT*(-K1R(1)*XRO(1)-K1R(2)*XRO(2)
     X    -K1R(3)*XRO(3)-K2R*XRO(4)-K3R*BADNO(3))

      DO I=1,3
      XRI2(I)=DT*
     X    ((AVR(I,1)-BVR(I)*K1R(1))*(XRO(1)+XRI1(1))
     X    +(AVR(I,2)-BVR(I)*K1R(2))*(XRO(2)+XRI1(2))
     X    +(AVR(I,3)-BVR(I)*K1R(3))*(XRO(3)+XRI1(3))
     X    -BVR(I)*K2R*(XRO(4)+XRI1(4))
     X    -BVR(I)*(1+K3R)*BADN(3))
      END DO
      XRI2(4)=DT*(-K1R(1)*(XRO(1)+XRI1(1))
     X    -K1R(2)*(XRO(2)+XRI1(2))
     X    -K1R(3)*(XRO(3)+XRI1(3))
     X    -K2R*(XRO(4)+XRI1(4))-K3R*BADN(3))

      DO I=1,4
      XR(I)=XRO(I)+0.5*(XRI1(I)+XRI2(I))
      END DO
C
C***** UPDATE ALL THE DUMMY VARIABLES: *****
C
      DO I=1,9
      XXO(I)=XX(I)
      XYO(I)=XY(I)
      END DO
C
      DO I=1,5
      XZO(I)=XZ(I)
      END DO

      DO I=1,4
      XRO(I)=XR(I)
      END DO

      A2NO(1) = A2N(1)
      A2NO(2) = A2N(2)
      A2NO(3) = A2N(3)


      BADNO (1) = BADN (1)
      BADNO (2) = BADN (2)
      BADNO (3) = BADN (3)

      RETURN
      END
