C
C*****
C      Subroutine VMULT : MATRIX MULTIPLICATION.
C*****
C
      SUBROUTINE VMULT(A,B,C,K,L,M)
      DIMENSION A(K,L),B(K,L),C(K,M)
      DO 20 KK = 1,K
      DO 20 MM = 1,M
      C(KK,MM) = 0.0
      DO 20 LL = 1,L
      C(KK,MM) = C(KK,MM) + A(KK,LL)*B(LL,MM)
20    CONTINUE
      RETURN
      END
