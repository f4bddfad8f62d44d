C***** PROGRAM SEEDREPLAY *****
C
C     MCC: host program for the golden reference (not part of the seed;
C     the seed prints no host program).  It plays the role of the real
C     time program of Figure 1.1 around the transcribed listing:
C
C       once:      CALL WINIT2, CALL WINIT4
C       each row:  set ACA, WAA, BETAA, SQWASHI, VGSPD, WGUST and DT
C                  (Table 1.2), CALL WASHOPT3(MODE) or NEWOPT4(MODE),
C                  CALL JACKDRVR (desired legs LI, limited legs RLI,
C                  FLAG2), CALL INVPLF (pose SSI/BETAS from RLI),
C                  and, in OPERATE, advance the runway-roughness time T
C                  by DT at the END of the step (project decision:
C                  RESETC2 zeroes T, the first OPERATE step uses T = 0).
C
C     Usage: seed-replay --algo optimal|nonlinear [--dt S] < in > out
C       stdin : CSV, header exactly
C         t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,
C         w_gust                                  (one line)
C       stdout: CSV, header
C         t,mode,x,y,z,phi,theta,psi,xd,yd,zd,phid,thetad,psid,xdd,ydd,
C         zdd,l1..l6,r1..r6,sx,sy,sz,sphi,stheta,spsi,brake
C         every value ES17.9 (10 significant digits), blanks trimmed.
C       stderr: diagnostics (INVPLF's 'MATRIX IS SINGULAR' included).
C     Exit status 0, or 2 with a message naming the line (and column)
C     on a usage error or bad input.
C
C     DT defaults to 0.016 s, the step the listing's per-step constants
C     (MU*, EA, the 0.005 tilt feedback, NC2) are tuned for; another
C     --dt is passed through unconverted (the seed's raw behaviour).
C
      INCLUDE 'comint2.com'
      INCLUDE 'wcom2.com'
      INCLUDE 'optint3.com'
      INCLUDE 'matrix1c.com'
C
      CHARACTER*1024 LINE
      CHARACTER*256 ARG
      CHARACTER*40 FIELD
      CHARACTER*1400 OUTL
      CHARACTER*(*) HEADIN, HEADO1, HEADO2
      PARAMETER (HEADIN = 't,mode,ax,ay,az,p,q,r,phi,theta,psi,'//
     x  'on_ground,ground_speed,w_gust')
      PARAMETER (HEADO1 = 't,mode,x,y,z,phi,theta,psi,xd,yd,zd,'//
     x  'phid,thetad,psid,xdd,ydd,zdd,')
      PARAMETER (HEADO2 = 'l1,l2,l3,l4,l5,l6,r1,r2,r3,r4,r5,r6,'//
     x  'sx,sy,sz,sphi,stheta,spsi,brake')
      DOUBLE PRECISION TIN
      REAL VIN(12), DTIN, OUTV(34)
      INTEGER IALG, MODE, NLINE, IOS, I, NA, NCOMMA, LL, IC, IB, IE
      LOGICAL BADVAL
C
C     ---- command line ----
      IALG = 0
      DTIN = 0.016
      NA = IARGC()
      I = 1
 100  IF (I .GT. NA) GO TO 110
      CALL GETARG(I, ARG)
      IF (ARG .EQ. '--algo' .AND. I .LT. NA) THEN
        CALL GETARG(I+1, ARG)
        IF (ARG .EQ. 'optimal') THEN
          IALG = 1
        ELSE IF (ARG .EQ. 'nonlinear') THEN
          IALG = 2
        ELSE
          WRITE(0,'(3A)') 'seed-replay: unknown --algo ''',
     x      ARG(1:LEN_TRIM(ARG)), ''' (optimal|nonlinear)'
          CALL EXIT(2)
        END IF
        I = I + 2
      ELSE IF (ARG .EQ. '--dt' .AND. I .LT. NA) THEN
        CALL GETARG(I+1, ARG)
        READ(ARG, *, IOSTAT=IOS) DTIN
        IF (IOS .NE. 0 .OR. .NOT. (DTIN .GT. 0.)) THEN
          WRITE(0,'(A)') 'seed-replay: --dt needs a positive number'
          CALL EXIT(2)
        END IF
        I = I + 2
      ELSE
        WRITE(0,'(3A)') 'seed-replay: unknown argument ''',
     x    ARG(1:LEN_TRIM(ARG)), ''''
        WRITE(0,'(A)') 'usage: seed-replay --algo optimal|nonlinear'//
     x    ' [--dt S] < input.csv > output.csv'
        CALL EXIT(2)
      END IF
      GO TO 100
 110  IF (IALG .EQ. 0) THEN
        WRITE(0,'(A)') 'usage: seed-replay --algo optimal|nonlinear'//
     x    ' [--dt S] < input.csv > output.csv'
        CALL EXIT(2)
      END IF
C
C     CSV goes to stdout through unit 10; unit 6 (the listing's
C     WRITE(*,*)) is moved to stderr so it cannot corrupt the CSV.
      OPEN(10, FILE='/dev/stdout', ACTION='WRITE')
      OPEN(6, FILE='/dev/stderr', ACTION='WRITE')
C
C     ---- one-time initialisation (Figure 1.1) ----
      CALL WINIT2
      CALL WINIT4
C
C     ---- header ----
      NLINE = 1
      READ(5, '(A)', IOSTAT=IOS) LINE
      IF (IOS .NE. 0) THEN
        WRITE(0,'(A)') 'seed-replay: line 1: no header (empty input)'
        CALL EXIT(2)
      END IF
      CALL STRIPCR(LINE)
      IF (LINE .NE. HEADIN) THEN
        WRITE(0,'(A)') 'seed-replay: line 1: header must be exactly '//
     x    HEADIN
        CALL EXIT(2)
      END IF
      WRITE(10, '(A)') HEADO1//HEADO2
C
C     ---- one row per step ----
 200  READ(5, '(A)', IOSTAT=IOS) LINE
      IF (IOS .LT. 0) GO TO 900
      NLINE = NLINE + 1
      CALL STRIPCR(LINE)
      LL = LEN_TRIM(LINE)
      IF (LL .EQ. 0) GO TO 200
      NCOMMA = 0
      DO IC = 1, LL
        IF (LINE(IC:IC) .EQ. ',') NCOMMA = NCOMMA + 1
      END DO
      IF (NCOMMA .NE. 13) THEN
        WRITE(0,'(A,I0,A,I0,A)') 'seed-replay: line ', NLINE,
     x    ': expected 14 columns, found ', NCOMMA + 1, ''
        CALL EXIT(2)
      END IF
C     each field on its own, so that an empty or malformed field is
C     named by its column (list-directed input would skip it silently)
      IB = 1
      DO IC = 1, 14
        IE = INDEX(LINE(IB:LL), ',')
        IF (IE .EQ. 0) THEN
          IE = LL + 1
        ELSE
          IE = IB + IE - 1
        END IF
        FIELD = ' '
        IF (IE .GT. IB) FIELD = ADJUSTL(LINE(IB:IE-1))
        IF (LEN_TRIM(FIELD) .EQ. 0 .OR. INDEX(TRIM(FIELD), ' ') .GT. 0
     x      .OR. SCAN(FIELD, '/''"') .GT. 0) THEN
          WRITE(0,'(A,I0,A,I0,A)') 'seed-replay: line ', NLINE,
     x      ', column ', IC, ': empty or malformed value'
          CALL EXIT(2)
        END IF
        IF (IC .EQ. 1) THEN
          READ(FIELD, *, IOSTAT=IOS) TIN
        ELSE IF (IC .EQ. 2) THEN
          READ(FIELD, *, IOSTAT=IOS) MODE
        ELSE
          READ(FIELD, *, IOSTAT=IOS) VIN(IC - 2)
        END IF
        IF (IOS .NE. 0) THEN
          WRITE(0,'(A,I0,A,I0,3A)') 'seed-replay: line ', NLINE,
     x      ', column ', IC, ': not a number: ''',
     x      FIELD(1:LEN_TRIM(FIELD)), ''''
          CALL EXIT(2)
        END IF
        IB = IE + 1
      END DO
      IF ((TIN .NE. TIN) .OR. (ABS(TIN) .GT. HUGE(1.D0))) THEN
        WRITE(0,'(A,I0,A)') 'seed-replay: line ', NLINE,
     x    ', column 1: value is not finite'
        CALL EXIT(2)
      END IF
      IF (MODE .LT. 1 .OR. MODE .GT. 3) THEN
        WRITE(0,'(A,I0,A,I0,A)') 'seed-replay: line ', NLINE,
     x    ', column 2: mode ', MODE, ' is not 1, 2 or 3'
        CALL EXIT(2)
      END IF
      DO I = 1, 12
        BADVAL = (VIN(I) .NE. VIN(I)) .OR. (ABS(VIN(I)) .GT. HUGE(1.))
        IF (BADVAL) THEN
          WRITE(0,'(A,I0,A,I0,A)') 'seed-replay: line ', NLINE,
     x      ', column ', I + 2, ': value is not finite'
          CALL EXIT(2)
        END IF
      END DO
C
C     Table 1.2 inputs
      ACA(1) = VIN(1)
      ACA(2) = VIN(2)
      ACA(3) = VIN(3)
      WAA(1) = VIN(4)
      WAA(2) = VIN(5)
      WAA(3) = VIN(6)
      BETAA(1) = VIN(7)
      BETAA(2) = VIN(8)
      BETAA(3) = VIN(9)
      SQWASHI = VIN(10)
      VGSPD = VIN(11)
      WGUST = VIN(12)
      DT = DTIN
C
C     cueing algorithm, then Figure 1.1's JACKDRVR and INVPLF
      IF (IALG .EQ. 1) THEN
        CALL WASHOPT3(MODE)
      ELSE
        CALL NEWOPT4(MODE)
      END IF
      CALL JACKDRVR
      CALL INVPLF
C
C     runway-roughness time: advanced at the end of each OPERATE step
      IF (MODE .EQ. 3) T = T + DT
C
      OUTV(1) = X
      OUTV(2) = Y
      OUTV(3) = Z
      OUTV(4) = PHI
      OUTV(5) = THE
      OUTV(6) = PSI
      OUTV(7) = XD
      OUTV(8) = YD
      OUTV(9) = ZD
      OUTV(10) = PHID
      OUTV(11) = THED
      OUTV(12) = PSID
      OUTV(13) = XDD
      OUTV(14) = YDD
      OUTV(15) = ZDD
      DO I = 1, 6
        OUTV(15 + I) = LI(I)
        OUTV(21 + I) = RLI(I)
      END DO
      OUTV(28) = SSI(1)
      OUTV(29) = SSI(2)
      OUTV(30) = SSI(3)
      OUTV(31) = BETAS(1)
      OUTV(32) = BETAS(2)
      OUTV(33) = BETAS(3)
      OUTV(34) = FLAG2
C
      WRITE(FIELD, '(ES25.16)') TIN
      OUTL = ADJUSTL(FIELD)
      LL = LEN_TRIM(OUTL)
      WRITE(FIELD, '(I1)') MODE
      OUTL = OUTL(1:LL)//','//FIELD(1:1)
      LL = LL + 2
      DO I = 1, 34
        WRITE(FIELD, '(ES17.9)') OUTV(I)
        FIELD = ADJUSTL(FIELD)
        OUTL = OUTL(1:LL)//','//FIELD(1:LEN_TRIM(FIELD))
        LL = LL + 1 + LEN_TRIM(FIELD)
      END DO
      WRITE(10, '(A)') OUTL(1:LL)
      GO TO 200
C
 900  CLOSE(10)
      END
C
C     Drop a trailing carriage return (CSV written on Windows).
      SUBROUTINE STRIPCR(LINE)
      CHARACTER*(*) LINE
      INTEGER L
      L = LEN_TRIM(LINE)
      IF (L .GT. 0) THEN
        IF (LINE(L:L) .EQ. CHAR(13)) LINE(L:L) = ' '
      END IF
      RETURN
      END
