C
C   Yaw Filter Neurocomputing Solver for the Riccati Equation
C
      SUBROUTINE NFILR

      INCLUDE 'comint2.com'

      INCLUDE 'nopt4.com'

      REAL SPR(5,5), SUMER, SUMPR, SUMPRT
      REAL PAPR(5,5), UPBR(5,5), UAPR(5,5), APUR(5,5)
      REAL EUR(5,5), UR(5), PZR(5)

C
C   Compute Prescribed Nonlinearity Alpha
C
      ALPR=PSI*Q2R*PSI
      IF(ALPR.GE.ALPRMAX) ALPR=ALPRMAX
      DO I=1,5
      APR(I,I)=APRO(I)+ALPR
      END DO

C
C   Start Training Iterations & Initialize Variables
C
      DO L=1,3

      DO I=1,5
      DO J=1,5
      SPR(I,J)=0.
      UPBR(I,J)=0.
      PAPR(I,J)=0.
      UAPR(I,J)=0.
      APUR(I,J)=0.
      END DO
      END DO

C
C   Compute Matrix Products SP and PA
C
      DO I=1,5
      DO J=1,5
      DO K=1,5
      SPR(I,J)=SPR(I,J)+BRBR(I,K)*PR(K,J)
      END DO
      END DO
      DO K=1,5
      PAPR(I,1)=PAPR(I,1)+PR(I,K)*APR(K,1)
      PAPR(I,3)=PAPR(I,3)+PR(I,K)*APR(K,3)
      PAPR(I,5)=PAPR(I,5)+PR(I,K)*APR(K,5)
      END DO
      PAPR(I,2)=PR(I,1)*APR(1,2)+PR(I,2)*APR(2,2)
      PAPR(I,4)=PR(I,4)*APR(4,4)
      END DO

C
C   Compute Error Signal v, Vector p and Matrix Product pz
C   Note: Matrix Product A'P is transpose of PA by symmetry of P


C

      DO I=1,5
      UR(I)=0.
      PZR(I)=0.
      DO J=1,5
      IF(I.LE.J) THEN
      SUMER=0.
      DO K=1,5
      SUMER=SUMER+PR(I,K)*SPR(K,J)
      END DO
      EUR(I,J)=SUMER-PAPR(I,J)-PAPR(J,I)-R1PR(I,J)
      EUR(J,I)=EUR(I,J)
      END IF
      UR(I)=UR(I)+EUR(I,J)*ZR(L,J)
      PZR(I)=PZR(I)+PR(I,J)*ZR(L,J)
      END DO
      END DO

C

C

C     Compute Matrix Product Avz

C

      DO I=1,2
      DO J=1,5
      DO K=1,3
      APUR(I,J)=APUR(I,J)+APR(I,K)*UR(K)*ZR(L,J)
      END DO
      APUR(I,J)=APUR(I,J)+APR(I,5)*UR(5)*ZR(L,J)
      END DO
      END DO
      DO I=3,4
      DO J=1,5
      APUR(I,J)=APUR(I,J)+APR(I,1)*UR(1)*ZR(L,J)
      DO K=3,5
      APUR(I,J)=APUR(I,J)+APR(I,K)*UR(K)*ZR(L,J)
      END DO
      END DO
      END DO
      DO J=1,5
      APUR(5,J)=APR(5,5)*UR(5)*ZR(L,J)
      END DO

C

C

C     Compute Matrix Product vzA

C

      DO I=1,5
      DO K=1,5
      UAPR(I,1)=UAPR(I,1)+UR(I)*ZR(L,K)*APR(K,1)
      UAPR(I,3)=UAPR(I,3)+UR(I)*ZR(L,K)*APR(K,3)
      UAPR(I,5)=UAPR(I,5)+UR(I)*ZR(L,K)*APR(K,5)
      END DO
      UAPR(I,2)=UR(I)*ZR(L,1)*APR(1,2)
     x    +UR(I)*ZR(L,2)*APR(2,2)
      UAPR(I,4)=UR(I)*ZR(L,4)*APR(4,4)
      END DO

C

C

C     Compute Matrix Product vp'S

C

      DO I=1,5
      DO J=1,4


      DO K=1,4
      UPBR(I,J)=UPBR(I,J)+UR(I)*PZR(K)*BRBR(K,J)
      END DO
      END DO
      END DO
C
C Sum Avz + vzA + vp'S and integrate to update Riccati Solution P
C
      DO I=1,5
      DO J=1,5
      IF(I.LE.J) THEN
      SUMPR=APUR(I,J)+UAPR(I,J)-UPBR(I,J)
      IF(I.NE.J) THEN
      SUMPRT=APUR(J,I)+UAPR(J,I)-UPBR(J,I)
      ELSE
      SUMPRT=SUMPR
      END IF
      PR(I,J)=PR(I,J)+MUR*(SUMPR+SUMPRT)
      PR(J,I)=PR(I,J)
      END IF
      END DO
      END DO

      END DO

      RETURN
      END
