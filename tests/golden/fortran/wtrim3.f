      SUBROUTINE WTRIM3
C
C      THIS ROUTINE USES TILT ANGLES TO TRIM OUT ANY INITIAL
C      STEADY-STATE LONGITUDINAL OR LATERAL ACCELERATIONS
C
      INCLUDE 'optint3.com'
C
      INCLUDE 'comint2.com'
C
C      First-Order Washout Filters to Obtain Angular Rates
C
      XH(1)=XHO(1)+DT*(-T1D0*(XHO(1)+T1N1*ACAO(2)))
      BSDT(1)=XH(1)+T1N1*ACA(2)
      XH(2)=XHO(2)+DT*(-T2D0*(XHO(2)+T2N1*ACAO(1)))
      BSDT(2)=XH(2)+T2N1*ACA(1)
C
C      Integrate Rates to Obtain Angular Displacements
C
      DO K=1,2
      BETAST(K)=BETASTO(K)+DT*0.5*(BSDT(K)+BSDTO(K))
      BSDTO(K)=BSDT(K)
      BETASTO(K)=BETAST(K)
      BETASTLO(K)=BETASTO(K)
      XHO(K)=XH(K)
      ACAO(K)=ACA(K)
      END DO
C
C      Assign Variable Names To Match Modified Algorithm
C      For Input to JACKDRVR
C
      PHI = BETAST(1)
      THE = BETAST(2)
      PHID = BSDT(1)
      THED = BSDT(2)
C
      RETURN
      END
