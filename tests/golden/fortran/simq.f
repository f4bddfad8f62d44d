      SUBROUTINE SIMQ(A,B,N,KS)
      DIMENSION A(36),B(6)
      TOL=0.
      KS=0
      JJ=-N
      DO 65 J=1,N
      JY=J+1
      JJ=JJ+N+1
      BIGA=0.
      IT=JJ-J
      DO 30 I=J,N
      IJ=IT+I
      IF (ABS (BIGA) -ABS (A (IJ) ) ) 20,30,30
20    BIGA=A (IJ)
      IMAX=I
30    CONTINUE
      IF (ABS (BIGA) -TOL) 35,35,40
35    KS=1
      RETURN
40    I1=J+N*(J-2)
      IT=IMAX-J
      DO 50 K=J,N
      I1=I1+N
      I2=I1+IT
      SAVE1=A (I1)
      A (I1) =A (I2)
      A (I2) =SAVE1
50    A (I1) =A (I1) /BIGA
      SAVE1=B (IMAX)
      B (IMAX) =B (J)
      B (J) =SAVE1/BIGA
      IF (J-N) 55,70,55
55    IQS=N*(J-1)
      DO 65 IX=JY,N
      IXJ=IQS+IX
      IT=J-IX
      DO 60 JX=JY,N
      IXJX=N*(JX-1)+IX
      JJX=IXJX+IT
60    A (IXJX) =A (IXJX) - (A (IXJ) *A (JJX) )
65    B (IX) =B (IX) - (B (J) *A (IXJ) )
70    NY=N-1
      IT=N*N
      DO 80 J=1,NY
      IA=IT-J
      IB=N-J
      IC=N
      DO 80 K=1,J
      B (IB) =B (IB) -A (IA) *B (IC)
      IA=IA-N
80    IC=IC-1
      RETURN
      END

C
