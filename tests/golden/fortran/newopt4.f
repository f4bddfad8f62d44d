C***** SUBROUTINE NEWOPT4.F *****
C
C NONLINEAR WASHOUT ALGORITHM: ANG. VELOCITY DEVELOPMENT.
C GIVEN A/C ACCELS ACA AND EULER RATES BETAAD,
C COMPUTE SIMULATOR INERTIAL DISPLACEMENT AND EULER ANGLES.
C
      SUBROUTINE NEWOPT4 (MODE)

      INCLUDE 'comint2.com'

      INCLUDE 'wcom2.com'

      INCLUDE 'optint3.com'

      INCLUDE 'nopt4.com'

      INCLUDE 'matrix1c.com'

C DATA IRESET/0/, IHOLD/0/

C
C Compute Fairing Parameters
C
      SQWASH=SQWASHP*EA+SQWASHI*(1.0-EA)
      DELSQ=MAX(MIN(SQWASH-SQWASHP,1.0),-1.0)
      SQWASHP=SQWASH+DELSQ

      A=1.0-SQWASHP
      AA=1.0-SQWASHI

C
C Fairing of Heave Nonlinear Gain and Limit
C
      GZ4(1)=AA*GZ40(1)+SQWASHI*GZ4S(1)
      GZ4(2)=AA*GZ40(2)+SQWASHI*GZ4S(2)
      GZ4(3)=AA*GZ40(3)+SQWASHI*GZ4S(3)
      AMX4=AA*AMX40+SQWASHI*AMX4S

C
C Fairing of Runway Roughness Amplitude
C
      XKA=A*XKA0+SQWASHP*XKAS

      IF(MODE.EQ.1) THEN
      H = DT

C
C Set "old" variables for future use in HOLD and OPERATE modes
C
      DO I=1,3
      A2NO(I)=0.
      BADNO(I)=0.
      END DO

      DO I=1,9
      XXO(I)=0.
      XYO(I)=0.
      END DO
C MCC-ERRATUM: the listing repeats an END DO at the top of the next
C page here (closing no loop, the same page-break duplication as at
C the ends of NFILX and NFILY); it is dropped.
C     END DO

      DO J=1,11
      DO I=1,11
      IF (I.GE.J) THEN
      PX(I,J)=PXVEC((J-1)*11-J*(J-1)/2+I)
      PX(J,I)=PX(I,J)
      PY(I,J)=PYVEC((J-1)*11-J*(J-1)/2+I)
      PY(J,I)=PY(I,J)
      END IF
      END DO
      END DO

      DO I=1,4
      XRO(I)=0.
      END DO

      DO J=1,5
      DO I=1,5
      IF (I.GE.J) THEN
      PR(I,J)=PRVEC((J-1)*5-J*(J-1)/2+I)
      PR(J,I)=PR(I,J)
      END IF
      END DO
      END DO

      DO I=1,5
      XZO(I)=0.
      END DO

      DO J=1,6
      DO I=1,6
      IF (I.GE.J) THEN
      PZ(I,J)=PZVEC((J-1)*6-J*(J-1)/2+I)
      PZ(J,I)=PZ(I,J)
      END IF
      END DO
      END DO


      CALL RESETC2

C
C Set "old" variables for future use in HOLD and OPERATE modes
C
      BETASRO(1)=PHI
      BETASRO(2)=THE
      BSDRO(1)=PHID
      BSDRO(2)=THED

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

      IF(MODE.EQ.2) THEN
      CALL WTRIM3
      END IF

C
C
C   Compute Augmented Acceleration from W-Gust
C
      IF(MODE.EQ.3) THEN
      WGAV=0.5*(WGUST+WGUSTO)
      XT=XTO+DT*(-G2D1*XTO+XT2O+(G2N1-G2D1*G2N2)*WGAV)
      XTAV=0.5*(XT+XTO)
      XT2=XT2O+DT*(-G2D0*XTAV+(G2N0-G2D0*G2N2)*WGAV)
      ACZT=XT+G2N2*WGUST
      XTO=XT
      XT2O=XT2
      WGUSTO=WGUST

C
C   (first-order turbulence model no longer used)
C
C MCC-ERRATUM: the four first-order lines below are printed as code
C but, as in WASHOPT3, they are the retired first-order model (the
C comment above says so): executed they would overwrite the
C second-order ACZT.  They are comments here.
C     XT=XTO+DT*(-G1D0*XTO+(G1N0-G1D0*G1N1)*WGUSTO)
C     XTO=XT
C     WGUSTO=WGUST
C     ACZT=XT+G1N1*WGUST
      END IF

      CALL LIBA
      CALL GAINOPT4
      A2N(3)=A2N(3)+GT4*ACZT

      IF(MODE.EQ.3) THEN
      CALL NFILX
      CALL NFILY
      CALL NFILZ
      CALL NFILR
      CALL STATE4
      ELSE IF(MODE.EQ.2) THEN
      CALL STATE4
      CALL STATE4
      CALL STATE4
      CALL STATE4
      END IF

      IF(MODE.EQ.3) CALL INTEG4

1     RETURN
      END

C
C
