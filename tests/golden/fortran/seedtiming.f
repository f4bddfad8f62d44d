C***** PROGRAM SEEDTIMING *****
C
C     MCC: peer timings of the seed's listing (not part of the seed).
C     Compiled with the reference's flags (gfortran -O2, single
C     precision REAL, -fno-automatic), linked either with the listing
C     as printed (3 presentations: target seed-timing) or with the
C     variant whose NFIL* presentation loops run over all n
C     (11, 11, 6, 5: target seed-timing-all).
C
C     Timed, each on a realistic OPERATE input (a 64 s combination of
C     surge, sway, heave, roll, pitch and yaw cues with a vertical gust,
C     precomputed into arrays so that only 12 stores per step are added
C     to the step, replayed forward and backward so that it stays
C     continuous; sized so that no leg reaches its braking region: the
C     program prints how many timed leg steps had the brake set):
C       optimal    WASHOPT3(3): fairing, turbulence, LIBA, GAINOPT3,
C                  OFIL3, INTEG3
C       nonlinear  NEWOPT4(3): fairing, turbulence, LIBA, GAINOPT4,
C                  NFILX/NFILY/NFILZ/NFILR, STATE4, INTEG4
C       legs       JACKDRVR (extensions, braking test, clamp and
C                  bookkeeping) + INVPLF (warm-started Newton-Raphson),
C                  replaying the desired poses of the optimal run
C     Each figure is the median over NREP batches of the batch mean,
C     in microseconds per step (SYSTEM_CLOCK, INTEGER*8 counts).
C
      INCLUDE 'comint2.com'
      INCLUDE 'wcom2.com'
      INCLUDE 'optint3.com'
      INCLUDE 'matrix1c.com'
C
      INTEGER NIN, NREP
      PARAMETER (NIN = 4000, NREP = 31)
      REAL VIN(12, NIN), POSE(15, NIN)
      DOUBLE PRECISION TOPT(NREP), TNL(NREP), TLEG(NREP)
      DOUBLE PRECISION TMED, TMIN, TMAX
      INTEGER K, I, IR, NOPT, NNL, NLEG
      COMMON /TIMCNT/ NBRAKE
      REAL TT
C
      NOPT = 20000
      NNL = 2000
      NLEG = 20000
C
C     ---- the input: 64 s of mixed cues at 62.5 Hz ----
      DO K = 1, NIN
        TT = 0.016 * REAL(K - 1)
        VIN(1, K) = 0.8 * SIN(0.35 * TT) + 0.3 * SIN(1.7 * TT)
        VIN(2, K) = 0.5 * SIN(0.27 * TT + 1.0)
        VIN(3, K) = 0.6 * SIN(0.9 * TT + 0.3) + 0.2 * SIN(4.1 * TT)
        VIN(4, K) = 0.03 * SIN(0.6 * TT + 0.5)
        VIN(5, K) = 0.04 * SIN(0.45 * TT + 2.0)
        VIN(6, K) = 0.03 * SIN(0.2 * TT)
        VIN(7, K) = 0.03 * SIN(0.3 * TT)
        VIN(8, K) = 0.03 * SIN(0.25 * TT + 0.7)
        VIN(9, K) = 0.2 * SIN(0.05 * TT)
        VIN(10, K) = 0.
        VIN(11, K) = 0.
        VIN(12, K) = 1.5 * SIN(1.3 * TT) + 0.8 * SIN(3.7 * TT + 1.)
      END DO
C
      CALL WINIT2
      CALL WINIT4
      DT = 0.016
C
C     ---- optimal: one RESET step, then OPERATE ----
      CALL SETIN(VIN(1, 1))
      CALL WASHOPT3(1)
      CALL JACKDRVR
      CALL INVPLF
C     record the desired poses for the legs timing (and warm up)
      DO K = 1, NIN
        CALL SETIN(VIN(1, K))
        CALL WASHOPT3(3)
        T = T + DT
        POSE(1, K) = X
        POSE(2, K) = Y
        POSE(3, K) = Z
        POSE(4, K) = XD
        POSE(5, K) = YD
        POSE(6, K) = ZD
        POSE(7, K) = XDD
        POSE(8, K) = YDD
        POSE(9, K) = ZDD
        POSE(10, K) = PHI
        POSE(11, K) = THE
        POSE(12, K) = PSI
        POSE(13, K) = PHID
        POSE(14, K) = THED
        POSE(15, K) = PSID
      END DO
      DO IR = 1, NREP
        CALL BATCHO(VIN, NIN, NOPT, TOPT(IR))
      END DO
C
C     ---- legs: JACKDRVR + INVPLF on the recorded poses ----
      DO IR = 1, NREP
        CALL BATCHL(POSE, NIN, NLEG, TLEG(IR))
      END DO
C
C     ---- nonlinear: one RESET step, then OPERATE ----
      CALL SETIN(VIN(1, 1))
      CALL NEWOPT4(1)
      DO K = 1, NIN / 4
        CALL SETIN(VIN(1, K))
        CALL NEWOPT4(3)
        T = T + DT
      END DO
      DO IR = 1, NREP
        CALL BATCHN(VIN, NIN, NNL, TNL(IR))
      END DO
C
      CALL STATS(TOPT, NREP, TMED, TMIN, TMAX)
      WRITE(*, 10) 'optimal  (WASHOPT3, OPERATE)       ', TMED, TMIN,
     x  TMAX
      CALL STATS(TNL, NREP, TMED, TMIN, TMAX)
      WRITE(*, 10) 'nonlinear (NEWOPT4, OPERATE)       ', TMED, TMIN,
     x  TMAX
      CALL STATS(TLEG, NREP, TMED, TMIN, TMAX)
      WRITE(*, 10) 'legs (JACKDRVR + braking + INVPLF) ', TMED, TMIN,
     x  TMAX
      WRITE(*, '(A,I0,A)') '# legs: ', NBRAKE,
     x  ' timed steps with the brake set (FLAG2)'
      WRITE(*, '(A,4(1X,ES12.4))') '# last X, SSI(1), PHI, BETAS(1):',
     x  X, SSI(1), PHI, BETAS(1)
 10   FORMAT(A, ' median ', F10.4, ' us/step  (min ', F10.4,
     x  ', max ', F10.4, ')')
      END
C
C     Table 1.2 inputs of one step from the precomputed array.
      SUBROUTINE SETIN(V)
      REAL V(12)
      INCLUDE 'wcom2.com'
      INCLUDE 'optint3.com'
      ACA(1) = V(1)
      ACA(2) = V(2)
      ACA(3) = V(3)
      WAA(1) = V(4)
      WAA(2) = V(5)
      WAA(3) = V(6)
      BETAA(1) = V(7)
      BETAA(2) = V(8)
      BETAA(3) = V(9)
      SQWASHI = V(10)
      VGSPD = V(11)
      WGUST = V(12)
      RETURN
      END
C
C     One batch of N optimal OPERATE steps; mean time per step (us).
      SUBROUTINE BATCHO(VIN, NIN, N, US)
      INTEGER NIN, N, K, KK, IDIR
      REAL VIN(12, NIN)
      DOUBLE PRECISION US
      INTEGER*8 C0, C1, RATE
      INCLUDE 'wcom2.com'
      INCLUDE 'optint3.com'
C     the sweep position persists from batch to batch (static storage)
      DATA KK /1/, IDIR /1/
      CALL SYSTEM_CLOCK(C0, RATE)
      DO K = 1, N
        CALL PINGPONG(KK, IDIR, NIN)
        CALL SETIN(VIN(1, KK))
        CALL WASHOPT3(3)
        T = T + DT
      END DO
      CALL SYSTEM_CLOCK(C1)
      US = 1.D6 * DBLE(C1 - C0) / DBLE(RATE) / DBLE(N)
      RETURN
      END
C
C     One batch of N nonlinear OPERATE steps; mean time per step (us).
      SUBROUTINE BATCHN(VIN, NIN, N, US)
      INTEGER NIN, N, K, KK, IDIR
      REAL VIN(12, NIN)
      DOUBLE PRECISION US
      INTEGER*8 C0, C1, RATE
      INCLUDE 'wcom2.com'
      INCLUDE 'optint3.com'
C     the sweep position persists from batch to batch (static storage)
      DATA KK /1/, IDIR /1/
      CALL SYSTEM_CLOCK(C0, RATE)
      DO K = 1, N
        CALL PINGPONG(KK, IDIR, NIN)
        CALL SETIN(VIN(1, KK))
        CALL NEWOPT4(3)
        T = T + DT
      END DO
      CALL SYSTEM_CLOCK(C1)
      US = 1.D6 * DBLE(C1 - C0) / DBLE(RATE) / DBLE(N)
      RETURN
      END
C
C     One batch of N JACKDRVR + INVPLF calls on recorded desired poses.
      SUBROUTINE BATCHL(POSE, NIN, N, US)
      INTEGER NIN, N, K, KK, IDIR
      REAL POSE(15, NIN)
      DOUBLE PRECISION US
      INTEGER*8 C0, C1, RATE
      INCLUDE 'comint2.com'
      INCLUDE 'matrix1c.com'
      COMMON /TIMCNT/ NBRAKE
C     the sweep position persists from batch to batch (static storage)
      DATA KK /1/, IDIR /1/
      CALL SYSTEM_CLOCK(C0, RATE)
      DO K = 1, N
        CALL PINGPONG(KK, IDIR, NIN)
        X = POSE(1, KK)
        Y = POSE(2, KK)
        Z = POSE(3, KK)
        XD = POSE(4, KK)
        YD = POSE(5, KK)
        ZD = POSE(6, KK)
        XDD = POSE(7, KK)
        YDD = POSE(8, KK)
        ZDD = POSE(9, KK)
        PHI = POSE(10, KK)
        THE = POSE(11, KK)
        PSI = POSE(12, KK)
        PHID = POSE(13, KK)
        THED = POSE(14, KK)
        PSID = POSE(15, KK)
        CALL JACKDRVR
        CALL INVPLF
        IF (FLAG2 .NE. 0.) NBRAKE = NBRAKE + 1
      END DO
      CALL SYSTEM_CLOCK(C1)
      US = 1.D6 * DBLE(C1 - C0) / DBLE(RATE) / DBLE(N)
      RETURN
      END
C
C     Next index of a forward-backward sweep over 1..NIN, so that the
C     replayed input (and pose) sequence stays continuous (no jump from
C     the last sample back to the first).
      SUBROUTINE PINGPONG(KK, IDIR, NIN)
      INTEGER KK, IDIR, NIN
      IF (KK + IDIR .GT. NIN .OR. KK + IDIR .LT. 1) IDIR = -IDIR
      KK = KK + IDIR
      RETURN
      END
C
C     Median, minimum and maximum of N values (sorted in place).
      SUBROUTINE STATS(A, N, XMED, XMIN, XMAX)
      INTEGER N, I, J
      DOUBLE PRECISION A(N), XMED, XMIN, XMAX, S
      DO I = 2, N
        S = A(I)
        J = I - 1
 20     IF (J .GE. 1) THEN
          IF (A(J) .GT. S) THEN
            A(J + 1) = A(J)
            J = J - 1
            GO TO 20
          END IF
        END IF
        A(J + 1) = S
      END DO
      XMED = A((N + 1) / 2)
      XMIN = A(1)
      XMAX = A(N)
      RETURN
      END
