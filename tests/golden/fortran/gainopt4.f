C*****
C  NONLINEAR ALGORITHM NONLINEAR GAIN SUBROUTINE.
C  THE INPUT IS FIRST LIMITED AND THEN SCALED BY A POLYNOMIAL.
C*****
C
C MCC-ERRATUM: the printed listing carries a stray leading 'C' on
C every line from SUBROUTINE GAINOPT4 down to the last scaling line (the
C whole body); those lines are code and are restored here.  Genuine
C comment lines keep their C.
      SUBROUTINE GAINOPT4
C
      INCLUDE 'optint3.com'
C
      INCLUDE 'nopt4.com'
C
      REAL AA4(3),BA4(3)
C
C      Take Absolute Value of Input
C
      AA4(1)=ABS(A2(1))
      AA4(2)=ABS(A2(2))
      AA4(3)=ABS(A2(3))
      BA4(1)=ABS(BETAAD(1))
      BA4(2)=ABS(BETAAD(2))
      BA4(3)=ABS(BETAAD(3))
C
C      Limit Translational and Rotational Inputs
C
      AAM=MAX(AA4(1),AA4(2),AA4(3))
      BAM=MAX(BA4(1),BA4(2),BA4(3))
      IF(AAM.GT.AMX4) THEN
      RATIO=AMX4/AAM
      AA4(1)=AA4(1)*RATIO
      AA4(2)=AA4(2)*RATIO
      AA4(3)=AA4(3)*RATIO
      END IF
      IF(BAM.GT.BMX4) THEN
      RATIO=BMX4/BAM
      BA4(1)=BA4(1)*RATIO
      BA4(2)=BA4(2)*RATIO
      BA4(3)=BA4(3)*RATIO
      END IF
C
C      Perform Nonlinear Scaling of Inputs
C
      A2N(1)=(GX4(1)*AA4(1)+GX4(2)*AA4(1)**2.+GX4(3)*AA4(1)**3.)
     +    *SIGN(1.,A2(1))
      A2N(2)=(GY4(1)*AA4(2)+GY4(2)*AA4(2)**2.+GY4(3)*AA4(2)**3.)
     +    *SIGN(1.,A2(2))
      A2N(3)=(GZ4(1)*AA4(3)+GZ4(2)*AA4(3)**2.+GZ4(3)*AA4(3)**3.)
     +    *SIGN(1.,A2(3))
      BADN(1)=(GP4(1)*BA4(1)+GP4(2)*BA4(1)**2.+GP4(3)*BA4(1)**3.)
     +    *SIGN(1.,BETAAD(1))
      BADN(2)=(GQ4(1)*BA4(2)+GQ4(2)*BA4(2)**2.+GQ4(3)*BA4(2)**3.)
     +    *SIGN(1.,BETAAD(2))
      BADN(3)=(GR4(1)*BA4(3)+GR4(2)*BA4(3)**2.+GR4(3)*BA4(3)**3.)
     +    *SIGN(1.,BETAAD(3))

      RETURN
      END
C
