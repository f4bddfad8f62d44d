C***** SUBROUTINE WASHOPT3.FOR *****
C
C   OPTIMAL WASHOUT ALGORITHM: ANG. VELOCITY DEVELOPMENT.
C   GIVEN  A/C ACCELS ACA AND EULER RATES BETAAD,
C   COMPUTE SIMULATOR INERTIAL DISPLACEMENT AND EULER ANGLES.
C
C MCC-ERRATUM: the printed listing carries a stray leading 'C' on
C every line of the first page, from SUBROUTINE WASHOPT3 down to
C X4O(I)=0.; those lines are code and are restored here.  Genuine
C comment lines keep their C.
      SUBROUTINE WASHOPT3 (MODE)
C
      INCLUDE 'comint2.com'
C
      INCLUDE 'wcom2.com'
C
      INCLUDE 'optint3.com'
C
      INCLUDE 'wopt3.com'
C
      INCLUDE 'matrix1c.com'
C
C   Compute Fairing Parameters
C
      SQWASH=SQWASHP*EA+SQWASHI*(1.0-EA)
      DELSQ=MAX(MIN(SQWASH-SQWASHP,1.0),-1.0)
      SQWASHP=SQWASH+DELSQ
C
      A=1.0-SQWASHP
      AA=1.0-SQWASHI
C
C   Fairing of Heave Nonlinear Gain and Limit
C
      GZ3(1)=AA*GZ30(1)+SQWASHI*GZ3S(1)
      GZ3(2)=AA*GZ30(2)+SQWASHI*GZ3S(2)
      GZ3(3)=AA*GZ30(3)+SQWASHI*GZ3S(3)
      AMX3=AA*AMX30+SQWASHI*AMX3S
C
C   Fairing of Runway Roughness Amplitude
C
      XKA=A*XKA0+SQWASHP*XKAS
C
      IF(MODE.EQ.1) THEN
      H = DT
C
C   Set "old" variables for future use in OFIL3
C
      DO I=1,3
      A2NO(I)=0.
      BADNO(I)=0.
      END DO
C
      DO I=1,8
      X1O(I)=0.
      X2O(I)=0.
      X3O(I)=0.
      X4O(I)=0.
      END DO

      DO I=1,6
      X5O(I)=0.
      X6O(I)=0.
      END DO

      CALL RESETC2

C
C Set "old" variables for future use in HOLD and OPERATE modes
C

      ASIO(1)=XDD
      ASIO(2)=YDD
      ASIO(3)=ZDD
      VSIO(1)=XD
      VSIO(2)=YD
      VSIO(3)=ZD
      SSIO(1)=X
      SSIO(2)=Y
      SSIO(3)=Z
      BETASRO(1)=PHI
      BETASRO(2)=THE
      BETASRO(3)=PSI
      BSDRO(1)=PHID
      BSDRO(2)=THED
      BSDRO(3)=PSID

      DO I=1,2
      XHO(I)=0.
      ACAO(I)=0.
      BSDTO(I)=0.
      BETASTO(I)=0.
      BETASTLO(I)=0.
      XTO=0.
      XT2O=0.
      WGUSTO=0.
      ACZT=0.
      END DO

      GO TO 1
      END IF

      IF(MODE.EQ.2) CALL WTRIM3

C
C Compute Augmented Acceleration from W-Gust
C

      IF(MODE.EQ.3) THEN
      WGAV=0.5*(WGUST+WGUSTO)
      XT=XTO+DT*(-G1D1*XTO+XT2O+(G1N1-G1D1*G1N2)*WGAV)
      XTAV=0.5*(XT+XTO)
      XT2=XT2O+DT*(-G1D0*XTAV+(G1N0-G1D0*G1N2)*WGAV)
      ACZT=XT+G1N2*WGUST
      XTO=XT
      XT2O=XT2
      WGUSTO=WGUST

C
C (first-order turbulence model no longer used)


C
C      XT=XTO+DT* (-G1D0*XTO+ (G1N0-G1D0*G1N1) *WGUSTO)
C      ACZT=XT+G1N1*WGUSTO
C      XTO=XT
C      WGUSTO=WGUST
      END IF

      CALL LIBA
      CALL GAINOPT3
      A2N(3) =A2N(3) +GT2*ACZT

      CALL OFIL3

      IF (MODE.EQ.3) CALL INTEG3

1     RETURN
      END
C
