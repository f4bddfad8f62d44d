C***** matrix1c.com *****
C     MCC: written from the Section 7.4 variable listing.
C       AAIS(3,6)        Motion Base Actuator Coordinates (m)
C       BBII(3,6)        Fixed Base Actuator Coordinates (m)
C       RRS(3)           Vector from Motion Base Centroid to Pilot Head
C       LENEUT           Actuator Neutral Length (m)
C       LI(6)            Desired Actuator Extensions (m)
C       RLI(6), RLIO(6)  Actual Actuator Extensions (m)
C       LEGC(6)          Actual Actuator Extensions (in)
C       SSI(3)           Actual Simulator Displacements (m)
C       BETAS(3)         Actual Simulator Attitudes (rad)
C       BRAKE(6)         Actuator Braking Region Value
C       RATIO(6)         Actuator Braking Ratio
C       LAVAIL           Actuator Available Length (m)
C       RLID(6), RLIDO(6) Actuator Velocity (m/s)
C       RLIDD(6)         Actuator Acceleration (m/s/s)
C       FLAG(6)          Braking Region Flag (0 or 1)
C       FLAG2            Braking Region Flag (0 or 1)
C       IT2, NC2         Braking Recovery Indices
C       SUMFLAG          Sum of FLAG(6) Values
C     MCC-ERRATUM: under implicit typing LENEUT, LI, LAVAIL and LEGC
C     would be INTEGER; they are lengths, so they are declared REAL.
      REAL LENEUT, LI, LAVAIL, LEGC
      COMMON /MATRIX1C/ AAIS(3,6), BBII(3,6), RRS(3), LENEUT, LI(6),
     x  RLI(6), RLIO(6), LEGC(6), SSI(3), BETAS(3), BRAKE(6),
     x  RATIO(6), LAVAIL, RLID(6), RLIDO(6), RLIDD(6), FLAG(6),
     x  FLAG2, IT2, NC2, SUMFLAG
