C***** PROGRAM SEEDCHECK *****
C
C     MCC: structural checks of the transcribed listing that need no
C     C++ side (not part of the seed).  After WINIT2/WINIT4:
C       1. ZX and ZY (restored from the OCR gaps) and ZZ, ZR follow the
C          excitatory-vector pattern of every surviving column:
C          Z(J,J) = 1, Z(N,J) = +1 for J <= 6 (N = 11), all others -1
C          (ZZ and ZR: Z(J,J) = 1, all others -1), and are symmetric.
C       2. The unpacked P, S (BRB*) and R1' (R1P*) are symmetric (the
C          unpacking loops of WINIT4 / NEWOPT4 mirror each element).
C       3. INVPLF of JACKDRVR's legs at the zero pose returns the zero
C          pose, and the legs there equal the rounded LENEUT offset
C          (3.2650176 m of geometry against LENEUT = 3.2649: 1.18e-4 m).
C     Prints one line per check; exit status 1 if any fails.
C
      INCLUDE 'comint2.com'
      INCLUDE 'optint3.com'
      INCLUDE 'matrix1c.com'
      INCLUDE 'nopt4.com'
      INTEGER I, J, NBAD
      REAL ZWANT
      NBAD = 0
      CALL WINIT2
      CALL WINIT4
C
      DO J = 1, 11
        DO I = 1, 11
          IF (I .EQ. J) THEN
            ZWANT = 1.
          ELSE IF ((I .EQ. 11 .AND. J .LE. 6) .OR.
     x             (J .EQ. 11 .AND. I .LE. 6)) THEN
            ZWANT = 1.
          ELSE
            ZWANT = -1.
          END IF
          IF (ZX(I,J) .NE. ZWANT .OR. ZY(I,J) .NE. ZWANT) THEN
            WRITE(*,*) 'ZX/ZY mismatch at', I, J, ZX(I,J), ZY(I,J)
            NBAD = NBAD + 1
          END IF
          IF (PX(I,J) .NE. PX(J,I) .OR. PY(I,J) .NE. PY(J,I) .OR.
     x        BRBX(I,J) .NE. BRBX(J,I) .OR. BRBY(I,J) .NE. BRBY(J,I)
     x        .OR. R1PX(I,J) .NE. R1PX(J,I) .OR.
     x        R1PY(I,J) .NE. R1PY(J,I)) NBAD = NBAD + 1
        END DO
      END DO
      DO J = 1, 6
        DO I = 1, 6
          ZWANT = -1.
          IF (I .EQ. J) ZWANT = 1.
          IF (ZZ(I,J) .NE. ZWANT) NBAD = NBAD + 1
          IF (PZ(I,J) .NE. PZ(J,I)) NBAD = NBAD + 1
        END DO
      END DO
      DO J = 1, 5
        DO I = 1, 5
          ZWANT = -1.
          IF (I .EQ. J) ZWANT = 1.
          IF (ZR(I,J) .NE. ZWANT) NBAD = NBAD + 1
          IF (PR(I,J) .NE. PR(J,I)) NBAD = NBAD + 1
        END DO
      END DO
      IF (NBAD .EQ. 0) THEN
        WRITE(*,'(A)') 'ok: excitatory vectors ZX=ZY, ZZ, ZR follow'//
     x    ' the pattern; P, S, R1'' symmetric'
      ELSE
        WRITE(*,'(A,I0,A)') 'FAIL: ', NBAD, ' excitatory/symmetry'//
     x    ' mismatches'
      END IF
C
C     zero pose: JACKDRVR then INVPLF (H needed by the bookkeeping)
      H = 0.016
      CALL JACKDRVR
      CALL INVPLF
      DO I = 1, 6
        IF (ABS(LI(I) - 1.177E-4) .GT. 2.E-6) THEN
          WRITE(*,*) 'FAIL: neutral leg', I, LI(I)
          NBAD = NBAD + 1
        END IF
      END DO
      DO I = 1, 3
        IF (ABS(SSI(I)) .GT. 1.E-6 .OR. ABS(BETAS(I)) .GT. 1.E-6) THEN
          WRITE(*,*) 'FAIL: INVPLF at zero pose', I, SSI(I), BETAS(I)
          NBAD = NBAD + 1
        END IF
      END DO
      WRITE(*,'(A,6F11.7)') 'neutral legs LI (m):', (LI(I), I = 1, 6)
      IF (NBAD .NE. 0) CALL EXIT(1)
      WRITE(*,'(A)') 'ok: zero pose -> legs ~1.18e-4 m -> INVPLF zero'
      END
