C COMPUTE THE ACTUATOR EXTENSION COMMANDS BASED ON POSITION
C IN INERTIAL FRAME.
C
      SUBROUTINE JACKDRVR

      INCLUDE 'matrix1c.com'

      INCLUDE 'comint2.com'

      INCLUDE 'optint3.com'

      REAL DUMMY31A(3,1),LLIS(3,3),L1(6),L2(6),L3(6),LENGHTTOT(6)

      REAL LLIMH,LLIML

C
C***** Langley VMS motion system geometry *****
      DATA LENEUT/3.2649/
      DATA RRS/0.0254,-0.635,-2.1946/
      DATA AAIS/2.1117179, 0.0762, 0.0,
     x    2.1117179, -0.0762, 0.0,
     x    -0.98986594, -1.8669, 0.0,
     x    -1.12184942, -1.7907, 0.0,
     x    -1.12184942, 1.7907, 0.0,
     x    -0.98986594, 1.8669, 0.0/
      DATA BBII/ 1.5021179, 1.9812, 2.58064,
     x    1.5021179, -1.9812, 2.58064,
     x    0.96471232, -2.29147116, 2.58064,
     x    -2.46682768, -0.31027116, 2.58064,
     x    -2.46682768, 0.31027116, 2.58064,
     x    0.96471232, 2.29147116, 2.58064/
      DATA RLI/6*0./, SSI/3*0.0/, BETAS/3*0.0/
C*****
C
C McFadden Actuator Stroke Limit
C (When Used Replace LLIMH/LLIML with LLIM)
C DATA LLIM/0.92075/
C
C Langley VMS Actuator Stroke Limits
C MCC-ERRATUM: the four DATA lines below (LLIMH/LLIML, ACMAX, the
C braking flags and the actuator bookkeeping) carry a stray leading
C 'C' in the listing; they are code.  LLIM (McFadden) above stays a
C comment, as the text says it replaces LLIMH/LLIML only when used.
      DATA LLIMH/0.7864/,LLIML/0.6487/
C
      DATA ACMAX/0.7/
      DATA FLAG/6*0/,FLAG2/0/,IT2/400/,NC2/400/,SUMFLAG/0/
      DATA RLID/6*0./,RLIDD/6*0./,RLIO/6*0./,RLIDO/6*0./

C
C EXACT ANGLE COMPUTATIONS
C
      SINPHI = SIN(PHI)
C MCC-ERRATUM: the listing computes SINTH/COSTH from THI, which is
C not defined anywhere; the desired pitch is THE (comint2).
      SINTH = SIN(THE)
      SINPSI = SIN(PSI)
      COSPHI = COS(PHI)
      COSTH = COS(THE)
      COSPSI = COS(PSI)
C
C   FORM LLIS TRANSFORMATION MATRIX
C
      LLIS(1,1) = COSPSI*COSTH
      LLIS(2,1) = SINPSI*COSTH
      LLIS(3,1) = -SINTH
C MCC-ERRATUM: COSPFI (printed in five LLIS lines) is COSPHI.
      LLIS(1,2) = COSPSI*SINTH*SINPHI - SINPSI*COSPHI
      LLIS(2,2) = SINPSI*SINTH*SINPHI + COSPSI*COSPHI
      LLIS(3,2) = COSTH*SINPHI
      LLIS(1,3) = COSPSI*SINTH*COSPHI + SINPSI*SINPHI
      LLIS(2,3) = SINPSI*SINTH*COSPHI - COSPSI*SINPHI
      LLIS(3,3) = COSTH*COSPHI

C
C   Compute Leg Extensions
C
      DO JACK = 1,6
      CALL VMULT(LLIS,AAIS(1,JACK),DUMMY31A,3,3,1)
      L1(JACK) = DUMMY31A(1,1) + X - BBII(1,JACK)
      L2(JACK) = DUMMY31A(2,1) + Y - BBII(2,JACK)

      L3(JACK) = DUMMY31A(3,1) + Z - BBII(3,JACK)
      LENGHTTOT(JACK) = SQRT(L1(JACK)**2+L2(JACK)**2+L3(JACK)**2)
      LI(JACK)=LENGHTTOT(JACK) - LENEUT
      END DO

C
C***** JACK EXTENSION LIMITING *****
      DO JACK=1,6
      IF(FLAG(JACK).EQ.1) GOTO 5

C
C   Avail. Length for Same +/- Extension Limits
C   LAVAIL=LLIM-RLI(JACK)*SIGN(1.,RLID(JACK))
C
C   Avail. Length for Different +/- Extension Limits
C
      IF (RLI(JACK).GT.0.) THEN
      LAVAIL=LLIMH-RLI(JACK)*SIGN(1.,RLID(JACK))
      ELSE
      LAVAIL=LLIML-RLI(JACK)*SIGN(1.,RLID(JACK))
      END IF

C
      BRAKE(JACK)=ABS(RLID(JACK))**2-1.98*ACMAX*LAVAIL
      IF(BRAKE(JACK).LT.0.) GOTO 5
      FLAG(JACK)=1
      VLEAD=RLID(JACK)
      FLAG2=1
      DO JK=1,6
      IF(FLAG(JK).EQ.0) THEN
      RATIO(JK)=ABS(RLID(JK)/VLEAD)
      ELSE
      RATIO(JK)=1.
      END IF
      END DO

5     END DO
      SUMFLAG=FLAG(1)+FLAG(2)+FLAG(3)+FLAG(4)+FLAG(5)+FLAG(6)

C
C
C      When brake is set, determine if brake should be released
C
      DXX=ABS (X) -ABS (SSI (1))
      DYY=ABS (Y) -ABS (SSI (2))
      DZZ=ABS (Z) -ABS (SSI (3))
      DPHI=ABS (PHI) -ABS (BETAS (1))
      DTHE=ABS (THE) -ABS (BETAS (2))
      DPSI=ABS (PSI) -ABS (BETAS (3))
      DMAX=MAX (DXX, DYY, DZZ, DPHI, DTHE, DPSI)
      DMIN=MIN (DXX, DYY, DZZ, DPHI, DTHE, DPSI)
      IF ((DMAX.LE.1.E-5) .AND. (DMIN.LE.-0.01)) THEN
      ID=0
      ELSE
      ID=1
      END IF

      DO JACK=1, 6
      IF (FLAG (JACK) .EQ. 0) GOTO 20
      RLIDD (JACK) =-ACMAX*SIGN (1., RLID (JACK))
      RLID (JACK) = RLID (JACK) +RLIDD (JACK) *H
      GOTO 30
20    IF (SUMFLAG.EQ.0) GOTO 50
      IF (ABS (RLID (JACK)) .GT. 0.001) THEN
      RLIDD (JACK) =-ACMAX*SIGN (1., RLID (JACK)) *RATIO (JACK)
      RLID (JACK) = RLID (JACK) +RLIDD (JACK) *H
      END IF
30    IF (ABS (RLID (JACK)) .GT. (ACMAX*H)) THEN
      RLI (JACK) =RLI (JACK) +RLID (JACK) *H
      ELSE
      RLID (JACK) =0.
      FLAG (JACK) =0
      END IF
      GOTO 70
50    IF (FLAG2.EQ.0) GOTO 60
      IF (ID.NE.0) GOTO 70
      FLAG2=0
      IT2=0
60    RLI (JACK) =RLI (JACK) +
     +    (1.-COS (3.1416/2.*IT2/NC2)) * (LI (JACK) -RLI (JACK))
      IF ((JACK.EQ.6) .AND. (IT2.LT.NC2)) IT2=IT2+1
C
C MCC-ERRATUM: the END DO / DO JACK=1,6 pair and the clamp and
C bookkeeping lines below carry a stray leading 'C' in the listing;
C they are code.  The listing also jumps to label 70 (GOTO 70, twice)
C without printing it: 70 is the END DO that closes the braking
C loop, so a braked leg skips only the fade-in (Figure A.1), and the
C clamp and the velocity/acceleration bookkeeping run for all legs.
70    END DO
C
      DO JACK=1, 6
C
C      Same +/- Extension limits
C      RLI (JACK) =MIN (0.999*LLIM, MAX (-0.999*LLIM, RLI (JACK)))
C
C      Different +/- Extension Limits
      RLI (JACK) =MIN (0.999*LLIMH, MAX (-0.999*LLIML, RLI (JACK)))
C
      RLID (JACK) = (RLI (JACK) -RLIO (JACK)) /H
      RLIDD (JACK) = (RLID (JACK) -RLIDO (JACK)) /H
C
      RLIO (JACK) =RLI (JACK)
      RLIDO (JACK) =RLID (JACK)
C
      END DO


      RETURN
      END
