C
C   Heave Filter Neurocomputing Solver for the Riccati Equation
C
      SUBROUTINE NFILZ

      INCLUDE 'comint2.com'

      INCLUDE 'nopt4.com'

      REAL SPZ(6,6), SUMEZ, SUMPZ, SUMPZT
      REAL PAPZ(6,6), UPBZ(6,6), UAPZ(6,6), APUZ(6,6)
      REAL EUZ(6,6), UZ(6), PZZ(6)

C
C   Compute Prescribed Nonlinearity Alpha
C
      ALPZ=Z*Q2Z(1)*Z+ZD*Q2Z(2)*ZD
      IF(ALPZ.GT.ALPZMAX) ALPZ=ALPZMAX
      DO I=1,6
      APZ(I,I)=APZO(I)+ALPZ
      END DO

C
C   Start Training Iterations & Initialize Variables
C
      DO L=1,3

      DO I=1,6
      DO J=1,6
      SPZ(I,J)=0.
      PAPZ(I,J)=0.
      UPBZ(I,J)=0.
      UAPZ(I,J)=0.
      APUZ(I,J)=0.
      END DO
      END DO

C
C   Compute Matrix Product SP
C
      DO I=1,2
      DO J=1,6
      SPZ(I,J)=BRBZ(I,1)*PZ(1,J)
     x    +BRBZ(I,2)*PZ(2,J)+BRBZ(I,5)*PZ(5,J)
      END DO
      END DO
      DO J=1,6
      SPZ(5,J)=BRBZ(5,1)*PZ(1,J)
     x    +BRBZ(5,2)*PZ(2,J)+BRBZ(5,5)*PZ(5,J)
      END DO

C
C   Compute Matrix Product PA
C
      DO I=1,6
      PAPZ(I,1)=PZ(I,1)*APZ(1,1)+PZ(I,2)*APZ(2,1)


      PAPZ(I,2)=PZ(I,1)*APZ(1,2)+PZ(I,2)*APZ(2,2)
      PAPZ(I,3)=PZ(I,3)*APZ(3,3)
      PAPZ(I,4)=PZ(I,3)*APZ(3,4)+PZ(I,4)*APZ(4,4)
      PAPZ(I,5)=PZ(I,4)*APZ(4,5)+PZ(I,5)*APZ(5,5)
      PAPZ(I,6)=PZ(I,1)*APZ(1,6)+PZ(I,2)*APZ(2,6)
     x    +PZ(I,6)*APZ(6,6)
      END DO

C
C      Compute Error Signal v, Vector p and Matrix Product vz
C      Note: Matrix Product A'P is transpose of PA by symmetry of P
C
      DO I=1,6
      UZ(I)=0.
      PZZ(I)=0.
      DO J=1,6
      IF(I.LE.J) THEN

      SUMEZ=0.
      DO K=1,6
      SUMEZ=SUMEZ+PZ(I,K)*SPZ(K,J)
      END DO
      EUZ(I,J)=SUMEZ-PAPZ(J,I)-PAPZ(I,J)-R1PZ(I,J)
      EUZ(J,I)=EUZ(I,J)
      END IF
      UZ(I)=UZ(I)+EUZ(I,J)*ZZ(L,J)
      PZZ(I)=PZZ(I)+PZ(I,J)*ZZ(L,J)
      END DO
      END DO

C
C      Compute Matrix Product Avz
C
      DO I=1,2
      DO J=1,6
      APUZ(I,J)=APZ(I,1)*UZ(1)*ZZ(L,J)
     x    +APZ(I,2)*UZ(2)*ZZ(L,J)+APZ(I,6)*UZ(6)*ZZ(L,J)
      END DO
      END DO
      DO J=1,6
      APUZ(3,J)=APZ(3,3)*UZ(3)*ZZ(L,J)
     x    +APZ(3,4)*UZ(4)*ZZ(L,J)
      APUZ(4,J)=APZ(4,4)*UZ(4)*ZZ(L,J)
     x    +APZ(4,5)*UZ(5)*ZZ(L,J)
      APUZ(5,J)=APZ(5,5)*UZ(5)*ZZ(L,J)
      APUZ(6,J)=APZ(6,6)*UZ(6)*ZZ(L,J)
      END DO

C
C      Compute Matrix Product vza
C
      DO I=1,6
      UAPZ(I,1)=UZ(I)*ZZ(L,1)*APZ(1,1)+UZ(I)*ZZ(L,2)*APZ(2,1)
      UAPZ(I,2)=UZ(I)*ZZ(L,1)*APZ(1,2)+UZ(I)*ZZ(L,2)*APZ(2,2)
      UAPZ(I,3)=UZ(I)*ZZ(L,3)*APZ(3,3)
      UAPZ(I,4)=UZ(I)*ZZ(L,3)*APZ(3,4)+UZ(I)*ZZ(L,4)*APZ(4,4)
      UAPZ(I,5)=UZ(I)*ZZ(L,4)*APZ(4,5)+UZ(I)*ZZ(L,5)*APZ(5,5)
      UAPZ(I,6)=UZ(I)*ZZ(L,1)*APZ(1,6)
     x    +UZ(I)*ZZ(L,2)*APZ(2,6)+UZ(I)*ZZ(L,6)*APZ(6,6)



      END DO
C
C      Compute Matrix Product vp'S
C
      DO I=1,6
      DO J=1,2
      UPBZ(I,J)=UZ(I)*PZZ(1)*BRBZ(1,J)
     x    +UZ(I)*PZZ(2)*BRBZ(2,J)+UZ(I)*PZZ(5)*BRBZ(5,J)
      END DO
C MCC-ERRATUM: the OCR moved the continuation mark 'x' of the next
C statement one line up, onto UPBZ(I,5)=...; it belongs to the
C '+UZ(I)*PZZ(2)...' line, whose '+' is the operator.
      UPBZ(I,5)=UZ(I)*PZZ(1)*BRBZ(1,5)
     x    +UZ(I)*PZZ(2)*BRBZ(2,5)+UZ(I)*PZZ(5)*BRBZ(5,5)
      END DO
C
C      Sum Avz + vzA + vp'S and integrate to update Riccati Solution P
C
      DO I=1,6
      DO J=1,6
      IF(I.LE.J) THEN
      SUMPZ=APUZ(I,J)+UAPZ(I,J)-UPBZ(I,J)
      IF(I.NE.J) THEN
      SUMPZT=APUZ(J,I)+UAPZ(J,I)-UPBZ(J,I)
      ELSE
      SUMPZT=SUMPZ
      END IF
      PZ(I,J)=PZ(I,J)+MUZ*(SUMPZ+SUMPZT)
      PZ(J,I)=PZ(I,J)
      END IF
      END DO
      END DO
C
      END DO
C
      RETURN
      END
