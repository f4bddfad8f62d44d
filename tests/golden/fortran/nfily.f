C
C   Sway Filter Neurocomputing Solver for the Riccati Equation
C
      SUBROUTINE NFILY

      INCLUDE 'comint2.com'

      INCLUDE 'nopt4.com'

      REAL SPY(11,11), SUMEY, SUMPY, SUMPYT
      REAL PAPY(11,11), UPBY(11,11), UAPY(11,11), APUY(11,11)
      REAL EUY(11,11), UY(11), PZY(11)

C
C   Compute Prescribed Nonlinearity Alpha
C
      ALPY=Y*Q2Y(1)*Y+YD*Q2Y(2)*YD
      IF(ALPY.GT.ALPYMAX) ALPY=ALPYMAX
      DO I=1,11
      APY(I,I)=APYO(I)+ALPY
      END DO

C
C   Start Training Iterations & Initialize Variables
C
      DO L=1,3

      DO I=1,11
      DO J=1,11
      SPY(I,J)=0.0
      PAPY(I,J)=0.0
      UPBY(I,J)=0.0
      UAPY(I,J)=0.0
      APUY(I,J)=0.0
      END DO
      END DO

C
C   Compute Matrix Product SP
C
      DO I=1,6
      DO J=1,11
      DO K=1,6
      SPY(I,J)=SPY(I,J)+BRBY(I,K)*PY(K,J)
      END DO
      SPY(I,J)=SPY(I,J)+BRBY(I,9)*PY(9,J)
      END DO
      END DO
      DO J=1,11
      DO K=1,6
      SPY(9,J)=SPY(9,J)+BRBY(9,K)*PY(K,J)
      END DO
      SPY(9,J)=SPY(9,J)+BRBY(9,9)*PY(9,J)
      END DO

C
C   Compute Matrix Product PA

C

      DO I=1,11
      DO J=1,6
      DO K=1,6
      PAPY(I,J)=PAPY(I,J)+PY(I,K)*APY(K,J)
      END DO
      END DO
      PAPY(I,7)=PY(I,7)*APY(7,7)
      PAPY(I,8)=PY(I,7)*APY(7,8)+PY(I,8)*APY(8,8)
      PAPY(I,9)=PY(I,8)*APY(8,9)+PY(I,9)*APY(9,9)
      DO K=1,6
      PAPY(I,10)=PAPY(I,10)+PY(I,K)*APY(K,10)
      END DO
      PAPY(I,10)=PAPY(I,10)+PY(I,10)*APY(10,10)
      DO K=1,6
      PAPY(I,11)=PAPY(I,11)+PY(I,K)*APY(K,11)
      END DO
      PAPY(I,11)=PAPY(I,11)+PY(I,11)*APY(11,11)
      END DO

C

C

C     Compute Error Signal v, Vector p and Matrix Product vz

C

C     Note: Matrix Product A'P is transpose of PA by symmetry of P

C

      DO I=1,11
      UY(I)=0.
      PZY(I)=0.
      DO J=1,11
      IF(I.LE.J) THEN
      SUMEY=0.
      DO K=1,11
      SUMEY=SUMEY+PY(I,K)*SPY(K,J)
      END DO
      EUY(I,J)=SUMEY-PAPY(J,I)-PAPY(I,J)-R1PY(I,J)
      EUY(J,I)=EUY(I,J)
      END IF
      UY(I)=UY(I)+EUY(I,J)*ZY(L,J)
      PZY(I)=PZY(I)+PY(I,J)*ZY(L,J)
      END DO
      END DO

C

C

C     Compute Matrix Product Avz

C

      DO I=1,6
      DO J=1,11
      DO K=1,6
      APUY(I,J)=APUY(I,J)+APY(I,K)*UY(K)*ZY(L,J)
      END DO
      APUY(I,J)=APUY(I,J)+APY(I,10)*UY(10)*ZY(L,J)
     x    +APY(I,11)*UY(11)*ZY(L,J)
      END DO
      END DO
      DO J=1,11
      APUY(7,J)=APY(7,7)*UY(7)*ZY(L,J)
     x    +APY(7,8)*UY(8)*ZY(L,J)
      APUY(8,J)=APY(8,8)*UY(8)*ZY(L,J)
     x    +APY(8,9)*UY(9)*ZY(L,J)




      APUY(9,J)=APY(9,9)*UY(9)*ZY(L,J)
      APUY(10,J)=APUY(10,J)+APY(10,10)*UY(10)*ZY(L,J)
      APUY(11,J)=APUY(11,J)+APY(11,11)*UY(11)*ZY(L,J)
      END DO

C
C   Compute Matrix Product vzA
C
      DO I=1,11
      DO J=1,6
      DO K=1,6
      UAPY(I,J)=UAPY(I,J)+UY(I)*ZY(L,K)*APY(K,J)
      END DO
      END DO
      UAPY(I,7)=UY(I)*ZY(L,7)*APY(7,7)
      UAPY(I,8)=UY(I)*ZY(L,7)*APY(7,8)
     x    +UY(I)*ZY(L,8)*APY(8,8)
      UAPY(I,9)=UY(I)*ZY(L,8)*APY(8,9)
     x    +UY(I)*ZY(L,9)*APY(9,9)
      DO K=1,6
      UAPY(I,10)=UAPY(I,10)+UY(I)*ZY(L,K)*APY(K,10)
      END DO
      UAPY(I,10)=UAPY(I,10)+UY(I)*ZY(L,10)*APY(10,10)
      DO K=1,6
      UAPY(I,11)=UAPY(I,11)+UY(I)*ZY(L,K)*APY(K,11)
      END DO
      UAPY(I,11)=UAPY(I,11)+UY(I)*ZY(L,11)*APY(11,11)
      END DO

C
C   Compute Matrix Product vp'S
C
      DO I=1,11
      DO J=1,6
      DO K=1,6
      UPBY(I,J)=UPBY(I,J)+UY(I)*PZY(K)*BRBY(K,J)
      END DO
      UPBY(I,J)=UPBY(I,J)+UY(I)*PZY(9)*BRBY(9,J)
      END DO
      DO K=1,6
      UPBY(I,9)=UPBY(I,9)+UY(I)*PZY(K)*BRBY(K,9)
      END DO
      UPBY(I,9)=UPBY(I,9)+UY(I)*PZY(9)*BRBY(9,9)
      END DO

C
C   Sum Avz + vzA + vp'S and integrate to update Riccati Solution P
C
      DO I=1,11
      DO J=1,11
      IF(I.LE.J) THEN
      SUMPY=APUY(I,J)+UAPY(I,J)-UPBY(I,J)
      IF(I.NE.J) THEN
      SUMPYT=APUY(J,I)+UAPY(J,I)-UPBY(J,I)
      ELSE
      SUMPYT=SUMPY
      END IF
      PY(I,J)=PY(I,J)+MUY*(SUMPY+SUMPYT)
      PY(J,I)=PY(I,J)
      END IF
      END DO
      END DO
C
C MCC-ERRATUM: the listing prints END DO three more times here (the
C last lines of the page are repeated at the top of the next one);
C only one closes the presentation loop DO L.
      END DO

      RETURN
      END
