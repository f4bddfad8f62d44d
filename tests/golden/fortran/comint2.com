C***** comint2.com *****
C     MCC: the seed prints no .com file; this one is written from the
C     Section 7.1 variable listing (Variables Used in Optimal and
C     Nonlinear Algorithms): the desired platform states that the
C     cueing algorithms hand to JACKDRVR.
C       X, Y, Z           Desired Platform Displacements (m)
C       XD, YD, ZD        Desired Platform Velocities (m/s)
C       XDD, YDD, ZDD     Desired Platform Accelerations (m/s/s)
C       PHI, THE, PSI     Desired Platform Attitudes (rad)
C       PHID, THED, PSID  Desired Platform Angular Velocities (rad/s)
C     MCC: H (time step, s) is not in Section 7.  WASHOPT3/NEWOPT4 set
C     H = DT in RESET; RESETC2 and JACKDRVR use it.  JACKDRVR includes
C     only matrix1c, comint2 and optint3 and RESETC2 only comint2,
C     wcom2 and matrix1c, so H has to live in comint2 or matrix1c:
C     it is kept here.
      COMMON /COMINT2/ X, Y, Z, XD, YD, ZD, XDD, YDD, ZDD,
     x                 PHI, THE, PSI, PHID, THED, PSID, H
