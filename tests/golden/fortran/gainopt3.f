C*****
C OPTIMAL ALGORITHM NONLINEAR GAIN SUBROUTINE.
C THE INPUT IS FIRST LIMITED AND THEN SCALED BY A POLYNOMIAL.
C*****
C
C MCC-ERRATUM: the printed listing carries a stray leading 'C' on
C every line from SUBROUTINE GAINOPT3 down to the last scaling line (the
C whole body); those lines are code and are restored here.  Genuine
C comment lines keep their C.
      SUBROUTINE GAINOPT3
C
      INCLUDE 'optint3.com'
C
      INCLUDE 'wopt3.com'
C
      REAL AA(3),BA(3)
C
C Take Absolute Value of Input
C
      AA(1)=ABS(A2(1))
      AA(2)=ABS(A2(2))
      AA(3)=ABS(A2(3))
      BA(1)=ABS(BETAAD(1))
      BA(2)=ABS(BETAAD(2))
      BA(3)=ABS(BETAAD(3))
C
C Limit Translational and Rotational Inputs
C
      AAM=MAX(AA(1),AA(2),AA(3))
      BAM=MAX(BA(1),BA(2),BA(3))
      IF(AAM.GT.AMX3) THEN
      RATIO=AMX3/AAM
      AA(1)=AA(1)*RATIO
      AA(2)=AA(2)*RATIO
      AA(3)=AA(3)*RATIO
      END IF
      IF(BAM.GT.BMX3) THEN
      RATIO=BMX3/BAM
      BA(1)=BA(1)*RATIO
      BA(2)=BA(2)*RATIO
      BA(3)=BA(3)*RATIO
      END IF
C
C Perform Nonlinear Scaling of Inputs
C
      A2N(1)=(GX3(1)*AA(1)+GX3(2)*AA(1)**2.+GX3(3)*AA(1)**3.)
     +    *SIGN(1.,A2(1))
      A2N(2)=(GY3(1)*AA(2)+GY3(2)*AA(2)**2.+GY3(3)*AA(2)**3.)
     +    *SIGN(1.,A2(2))
      A2N(3)=(GZ3(1)*AA(3)+GZ3(2)*AA(3)**2.+GZ3(3)*AA(3)**3.)
     +    *SIGN(1.,A2(3))
      BADN(1)=(GP3(1)*BA(1)+GP3(2)*BA(1)**2.+GP3(3)*BA(1)**3.)
     +    *SIGN(1.,BETAAD(1))
      BADN(2)=(GQ3(1)*BA(2)+GQ3(2)*BA(2)**2.+GQ3(3)*BA(2)**3.)
     +    *SIGN(1.,BETAAD(2))
      BADN(3)=(GR3(1)*BA(3)+GR3(2)*BA(3)**2.+GR3(3)*BA(3)**3.)
     +    *SIGN(1.,BETAAD(3))

      RETURN

      END
