C
C   Surge Filter Neurocomputing Solver for the Riccati Equation
C
      SUBROUTINE NFILX

      INCLUDE 'comint2.com'

      INCLUDE 'nopt4.com'

      REAL SPX(11,11), SUMEX, SUMPX, SUMPXT
      REAL PAPX(11,11), UPBX(11,11), UAPX(11,11), APUX(11,11)
      REAL EUX(11,11), UX(11), PZX(11)

C
C   Compute Prescribed Nonlinearity Alpha
C
      ALPX=X*Q2X(1)*X+XD*Q2X(2)*XD
C MCC-ERRATUM: the listing tests and clamps ALPMAX, which WINIT4 never
C sets (implicitly 0.0); WINIT4 defines the surge limit as ALPXMAY
C (1.0), the one variable meant here (cf. ALPYMAX, ALPRMAX, ALPZMAX).
      IF(ALPX.GT.ALPXMAY) ALPX=ALPXMAY
      DO I=1,11
      APX(I,I)=APXO(I)+ALPX
      END DO

C
C   Start Training Iterations & Initialize Variables
C
      DO L=1,3

      DO I=1,11
      DO J=1,11
      SPX(I,J)=0.0
      PAPX(I,J)=0.0
      UPBX(I,J)=0.0
      UAPX(I,J)=0.0
      APUX(I,J)=0.0
      END DO
      END DO

C
C   Compute Matrix Product SP
C
      DO I=1,6
      DO J=1,11
      DO K=1,6
      SPX(I,J)=SPX(I,J)+BRBX(I,K)*PX(K,J)
      END DO
      SPX(I,J)=SPX(I,J)+BRBX(I,9)*PX(9,J)
      END DO
      END DO
      DO J=1,11
      DO K=1,6
      SPX(9,J)=SPX(9,J)+BRBX(9,K)*PX(K,J)
      END DO
      SPX(9,J)=SPX(9,J)+BRBX(9,9)*PX(9,J)
      END DO

C
C   Compute Matrix Product PA

C

      DO I=1,11
      DO J=1,6
      DO K=1,6
      PAPX(I,J)=PAPX(I,J)+PX(I,K)*APX(K,J)
      END DO
      END DO
      PAPX(I,7)=PX(I,7)*APX(7,7)
      PAPX(I,8)=PX(I,7)*APX(7,8)+PX(I,8)*APX(8,8)
      PAPX(I,9)=PX(I,8)*APX(8,9)+PX(I,9)*APX(9,9)
      DO K=1,6
      PAPX(I,10)=PAPX(I,10)+PX(I,K)*APX(K,10)
      END DO
      PAPX(I,10)=PAPX(I,10)+PX(I,10)*APX(10,10)
      DO K=1,6
      PAPX(I,11)=PAPX(I,11)+PX(I,K)*APX(K,11)
      END DO
      PAPX(I,11)=PAPX(I,11)+PX(I,11)*APX(11,11)
      END DO

C

C

C     Compute Error Signal v, Vector p and Matrix Product vz

C

C     Note: Matrix Product A'P is transpose of PA by symmetry of P

C

      DO I=1,11
      UX(I)=0.
      PZX(I)=0.
      DO J=1,11
      IF(I.LE.J) THEN
      SUMEX=0.
      DO K=1,11
      SUMEX=SUMEX+PX(I,K)*SPX(K,J)
      END DO
      EUX(I,J)=SUMEX-PAPX(J,I)-PAPX(I,J)-R1PX(I,J)
      EUX(J,I)=EUX(I,J)
      END IF
      UX(I)=UX(I)+EUX(I,J)*ZX(L,J)
      PZX(I)=PZX(I)+PX(I,J)*ZX(L,J)
      END DO
      END DO

C

C

C     Compute Matrix Product Avz

C

      DO I=1,6
      DO J=1,11
      DO K=1,6
      APUX(I,J)=APUX(I,J)+APX(I,K)*UX(K)*ZX(L,J)
      END DO
C MCC-ERRATUM: the OCR lost the column-6 continuation marks of the three
C '+APX(...)' lines of this block (NFILY prints them as 'x +APY(...)');
C the '+' is the operator, the marks are restored.
      APUX(I,J)=APUX(I,J)+APX(I,10)*UX(10)*ZX(L,J)
     x    +APX(I,11)*UX(11)*ZX(L,J)
      END DO
      END DO
      DO J=1,11
      APUX(7,J)=APX(7,7)*UX(7)*ZX(L,J)
     x    +APX(7,8)*UX(8)*ZX(L,J)
      APUX(8,J)=APX(8,8)*UX(8)*ZX(L,J)
     x    +APX(8,9)*UX(9)*ZX(L,J)
      APUX(9,J)=APX(9,9)*UX(9)*ZX(L,J)


      APUX(10,J)=APX(10,10)*UX(10)*ZX(L,J)
      APUX(11,J)=APX(11,11)*UX(11)*ZX(L,J)
      END DO

C
C   Compute Matrix Product vzA
C
      DO I=1,11
      DO J=1,6
      DO K=1,6
      UAPX(I,J)=UAPX(I,J)+UX(I)*ZX(L,K)*APX(K,J)
      END DO
      END DO
      UAPX(I,7)=UX(I)*ZX(L,7)*APX(7,7)
      UAPX(I,8)=UX(I)*ZX(L,7)*APX(7,8)
     x    +UX(I)*ZX(L,8)*APX(8,8)
      UAPX(I,9)=UX(I)*ZX(L,8)*APX(8,9)
     x    +UX(I)*ZX(L,9)*APX(9,9)
      DO K=1,6
      UAPX(I,10)=UAPX(I,10)+UX(I)*ZX(L,K)*APX(K,10)
      END DO
      UAPX(I,10)=UAPX(I,10)+UX(I)*ZX(L,10)*APX(10,10)
      DO K=1,6
      UAPX(I,11)=UAPX(I,11)+UX(I)*ZX(L,K)*APX(K,11)
      END DO
      UAPX(I,11)=UAPX(I,11)+UX(I)*ZX(L,11)*APX(11,11)
      END DO

C
C   Compute Matrix Product vp'S
C
      DO I=1,11
      DO J=1,6
      DO K=1,6
      UPBX(I,J)=UPBX(I,J)+UX(I)*PZX(K)*BRBX(K,J)
      END DO
      UPBX(I,J)=UPBX(I,J)+UX(I)*PZX(9)*BRBX(9,J)
      END DO
      DO K=1,6
      UPBX(I,9)=UPBX(I,9)+UX(I)*PZX(K)*BRBX(K,9)
      END DO
      UPBX(I,9)=UPBX(I,9)+UX(I)*PZX(9)*BRBX(9,9)
      END DO

C
C   Sum Avz + vzA + vp'S and integrate to update Riccati Solution P
C
      DO I=1,11
      DO J=1,11
      IF(I.LE.J) THEN
      SUMPX=APUX(I,J)+UAPX(I,J)-UPBX(I,J)
      IF(I.NE.J) THEN
      SUMPXT=APUX(J,I)+UAPX(J,I)-UPBX(J,I)
      ELSE
      SUMPXT=SUMPX
      END IF
      PX(I,J)=PX(I,J)+MUX*(SUMPX+SUMPXT)
      PX(J,I)=PX(I,J)
      END IF
      END DO
      END DO
C
C MCC-ERRATUM: the listing prints END DO twice more here (the last
C lines of the page are repeated at the top of the next one); only
C one closes the presentation loop DO L.
      END DO

      RETURN
      END
