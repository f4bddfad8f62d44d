      SUBROUTINE WINIT2
C
C      THIS ROUTINE LOADS THE INITIAL VALUES INTO THE WASHOUT
C      PARAMETER ARRAYS.

      INCLUDE 'comint2.com'

      INCLUDE 'wcom2.com'

      INCLUDE 'optint3.com'

      INCLUDE 'wopt3.com'

      INCLUDE 'matrix1c.com'

      REAL      DERIV(64)
C
      EQUIVALENCE (DERIV  (1), THESDD  )

C
C      INITIALIZATION OF ADAPTIVE ALGORITHM DERIVATIVES
C
      DO 10 I = 1,64
      DERIV(I) = 0.
10    CONTINUE
C
C***** WU *****
C NOTE:  RX,RY,RZ HAVE DIFFERENT MEANING FROM THOSE IN UTIAS REPORT.
C        R IS THE VECTOR FROM C.G. TO CENTROID OF A/C .
C        RX = SSIIN(1)
C        RY = SSIIN(2)
C        RZ = SSIIN(3)
      DATA RX/0./, RY/0./, RZ/0./
*****
C
C      FOR 737 MOTION BASE  RX,RY,RZ = 12.192,0.2286,1.7399
C
C      INTEGRATION CONSTANTS
C
C*****changed by wu*****
      DATA T      /0./
      DATA INT    /0/
      DATA NEQ    /30/

C***** CHANGED BY WU *****
C**  GAINS ARE CHANGED FOR CONVENIENCE OF COMPARISON
C**  BETWEEN NASA & ADAPTIVE ALGORITHMS.
C      DATA X1      /3.6576/
C      DATA SX0     /0.500/
C      DATA Y1      /2.4384/
C      DATA SY0     /0.50/
C      DATA Z1      /1.2192/
C      DATA SZ0     /0.50/
      DATA X1      /3.6576/


      DATA SX0      /1.0/
      DATA Y1       /2.4384/
      DATA SY0      /1.0/
      DATA Z1       /1.2192/
      DATA SZ0      /1.0/
C*****
      DATA P1       /.18/
      DATA SP0      /1.0/
      DATA Q1       /.5/
      DATA SQ0      /1.0/
      DATA R1       /.15/
      DATA SR0      /1.0/
C
C LONGITUDINAL PARAMETERS
C
      DATA WX       /0.00929/
      DATA BX       /0.01/
      DATA CX       /.2/
      DATA DX       /.707/
      DATA EX       /.25/
      DATA GAMX     /.1640419948/
      DATA KLX      /.3229173125/
      DATA KDX      /.0107639104/
      DATA KILX     /.02/
      DATA KIDX     /.5/
      DATA LAMXL    /-.1/
      DATA LAMXU    /1./
      DATA DELXL    /0./
      DATA DELXU    /1./
      DATA LAMXDL   /-.06/
      DATA DELXDL   /-1000./
      DATA LAMX0    /1.0/
      DATA DELX0    /0.5/
C
C DATA WX     /10.0/
C DATA BX     /80.0/
C DATA CX     /50.0/
C DATA DX     /4.5/
C DATA EX     /2.25/
C DATA GAMX   /.12/
C DATA KLX    /3.5/
C DATA KDX    /0.10/
C DATA KILX   /.02/
C DATA KIDX   /.5/
C DATA LAMXL  /-.1/
C DATA LAMXU  /1./
C DATA DELXL  /0./
C DATA DELXU  /1./
C DATA LAMXDL /-.06/
C DATA DELXDL /-1000./
C DATA LAMX0  /1.0/
C DATA DELX0  /1.0/
C
C LATERAL PARAMETERS
C
      DATA WY       /0.00929/



      DATA BY      /0.1/
      DATA CY      /2.0/
      DATA DY      /1.2727/
      DATA EY      /0.81/
C***** CHANGE BY WU *****
C DATA GAMY  /0.0328084/
      DATA GAMY  /.1640419948/
C*****
      DATA KLY      /0.516668/
      DATA KDY      /0.269098/
      DATA KILY     /.05/
      DATA KIDY     /1.5/
      DATA LAMYL    /-.1/
      DATA LAMYU    /.8/
      DATA DELYL    /0./
      DATA DELYU    /.3/
      DATA LAMYDL   /-.06/
      DATA DELYDL   /-.2/
      DATA LAMY0    /0.8/
      DATA DELY0    /0.3/

C
C DATA WY      /1500./
C DATA BY      /400.0/
C DATA CY      /100.0/
C DATA DY      /12.80/
C DATA EY      /10.24/
C DATA GAMY    /0.05/
C DATA KLY     /0.085/
C DATA KDY     /0.15/
C DATA KILY    /.05/
C DATA KIDY    /1.5/
C DATA LAMYL   /-.1/
C DATA LAMYU   /.2/
C DATA DELYL   /0./
C DATA DELYU   /.3/
C DATA LAMYDL  /-.06/
C DATA DELYDL  /-.04/
C DATA LAMY0   /0.2/
C DATA DELY0   /0.3/

C
C VERTICAL PARAMETERS
C
      DATA BZ      /.1/
      DATA CZ      /0.1/
      DATA DZ      /1.2727/
      DATA EZ      /.81/
      DATA KEZ     /.516669/
      DATA KIEZ    /.05/
      DATA ETAZL   /0./
      DATA ETAZU   /.25/
      DATA ETAZDL  /-.06/
      DATA ETAZ0   /.25/

C
C YAW PARAMETERS
C
      DATA BPS     /1.0/
      DATA EPS     /0.3/


      DATA KEPS /100.0/
      DATA KIEPS /0.1/
      DATA ETAPSU /1.0/
      DATA ETAPSL /0./
      DATA ETAPSDL /-.4/
      DATA ETAPSO /1./

C
C
C

C     TOUCHDOWN PARAMETERS

      DATA KLXS /3.229173125/
      DATA KILXS /.1/
      DATA LAMXDLS /-.1/
      DATA LAMX0S /1./

      DATA WYS /.009290304/
      DATA BYS /.01/
      DATA CYS /.2/
      DATA DYS /.707/
      DATA EYS /.25/
      DATA GAMYS /.1640419948/
      DATA KLYS /3.229173125/
      DATA KILYS /.1/
      DATA LAMYLS /-.1/
      DATA LAMYUS /1./
      DATA LAMYDLS /-.1/
      DATA LAMY0S /1.0/
      DATA ETAZUS /.5/
      DATA ETAZ0S /.5/

C
C
C

C     FLIGHT PARAMETERS

      KLX0 = KLX
      KILX0 = KILX
      LAMXDLO = LAMXDL
      LAMX00 = LAMX0

      WY0 = WY
      BY0 = BY
      CY0 = CY
      DY0 = DY
      EY0 = EY
      GAMY0 = GAMY
      KLY0 = KLY
      KILY0 = KILY
      LAMYLO = LAMYL
      LAMYU0 = LAMYU
      LAMYDLO = LAMYDL
      LAMY00 = LAMY0
      ETAZU0 = ETAZU
      ETAZ00 = ETAZO

C
C
C

C     Runway Roughness Parameters

      DATA XKA0/0./,XKAS/0.00027/,WB/30.0/,XKG/0.1/

C
C
C

C     Fairing Parameters


      DATA SQWASHI/0.0/,EA/0.939413/,SQWASHP/0.0/
C
C   COMPENSATION TERMS
C
      DATA CCXA    /.0069/
      DATA CCYA    /.0069/
      DATA CCZA    /.0069/
      DATA CCXV    /.15/
      DATA CCYV    /.15/
      DATA CCZV    /.133/
      DATA CCPS    /.12/
      DATA CCTH    /.12/
      DATA CCPH    /.12/
C
C   GRAVITATIONAL CONSTANT
C
      DATA G       /9.806178/
C
C   Initialization of Optimal Algorithm Inputs
C
      DATA SSI1/3*0.0/,VSI/3*0.0/,BETAS1/3*0.0/
C
C   Initialization of Dummy Variables
C
      DATA A2NO/3*0./,BADNO/3*0./
C MCC-ERRATUM: the OCR reads the filter states X1O..X6O (letter O, as
C in Section 7.2 and OFIL3) as X10..X60 (digit 0), which would be
C undeclared scalars; the arrays X1O..X6O are meant.
      DATA X1O/8*0./,X2O/8*0./,X3O/8*0./,X4O/8*0./
      DATA X5O/6*0./,X6O/6*0./
      DATA SSIO/3*0.0/,VSIO/3*0.0/,ASIO/3*0./
      DATA BSDTO/2*0.0/,BSDRO/3*0.0/
      DATA BETASRO/3*0.0/,BETASTO/2*0.0/,BETASTLO/2*0.0/
C MCC-ERRATUM: ACAO has 3 elements (optint3.com, Section 7.2); the
C printed ACAO/2*0.0/ initialises only 2, which gfortran rejects.
      DATA XHO/2*0.0/,ACAO/3*0.0/
      DATA T1N1,T1D0,T2N1,T2D0/-0.019,0.333333,0.019,0.333333/
C
C   Tilt Coordination Limit
C
      DATA BDLIM/0.0873/
C
C   Nonlinear Scaling Coefficients
C
      DATA GX/0.6,-0.046,0.0014/
      DATA GY/0.6,-0.064,0.0026/
      DATA GZ0/0.6,-0.082,0.0038/
      DATA GZS/0.6,-0.01,0.0/
      DATA GP/1.0,-1.35,0.6/
      DATA GQ/1.0,-0.5,0.0/
      DATA GR/1.1,-1.46,0.64/
C
C   Translational and Rotational Limits
C
      DATA AMX0/10./,BMX/1./,AMXS/50./
C
C   Parameters for optimal roll/sway channel filters.
C
      DATA R1N6,R1N5,R1N4,
     +    R1N3,R1N2,R1N1,R1N0,
     +    R2N6,R2N5,R2N4,
     +    R2N3,R2N2,R2N1,R2N0,
     +    R4N6,R4N5,R4N4,
     +    R4N3,R4N2,R4N1,R4N0,
     +    R1D5,R1D4,
     +    R1D3,R1D2,R1D1,R1D0/
     +    1.0006,   15.9733,   42.0572,
     +    56.8102,   43.5211,   16.2283,   1.2344,
     +    -0.0008,  -1.1663,   -4.7183,
     +    -3.5599,  -1.2765,   -0.0785,   0.0000,
     +    3.4188,   24.4014,   29.7868,
     +    -0.0048,   0.0000,   0.0000,   0.0000,
     +    16.3952,   43.7546,
     +    58.6718,   44.7900,   16.7041,   1.2927/



C
C Parameters for optimal pitch/surge channel filters.
C



      DATA P1N6,P1N5,P1N4,
     +    P1N3,P1N2,P1N1,P1N0,
     +    P2N6,P2N5,P2N4,
     +    P2N3,P2N2,P2N1,P2N0,
     +    P4N6,P4N5,P4N4,
     +    P4N3,P4N2,P4N1,P4N0,
     +    P1D5,P1D4,
     +    P1D3,P1D2,P1D1,P1D0/
     +    1.0006,   15.9733,   42.0572,
     +    56.8102,   43.5210,   16.2282,   1.2344,
     +    0.0008,    1.1663,    4.7183,
     +    3.5599,    1.2765,    0.0785,   -0.0000,
     +    3.4188,   24.4014,   29.7868,
     +    -0.0048,   0.0000,   0.0000,   0.0000,
     +    16.3952,   43.7546,
     +    58.6718,   44.7900,   16.7041,   1.2927/



C
C Parameters for optimal yaw channel filters.
C



      DATA Y1N4,Y1N3,Y1N2,Y1N1,Y1N0,
     +    Y1D3,Y1D2,Y1D1,Y1D0/
     +    0.9734, 11.7588,  1.6345,  0.0000,  0.0000,
     +    17.1168, 10.1205,  1.4510,  0.0232/



C
C Parameters for optimal heave channel filters.
C



      DATA H1N4,H1N3,H1N2,H1N1,H1N0,
     +    H1D3,H1D2,H1D1,H1D0/
     +    0.2779,  0.0540,  0.0000,  0.0000,  0.0000,
     +    1.5321,  1.1124,  0.2736,  0.0209/



C
C Nonlinear Scaling Coefficients
C



      DATA GX3/0.6,-0.055,0.002/
      DATA GY3/0.5,-0.055,0.002/
      DATA GZ30/0.6,-0.082,0.0038/
      DATA GZ3S/1.3,-0.0375,0.0003/




      DATA GP3/0.3,-0.3,0.1/
      DATA GQ3/0.4,-0.54,0.26/
      DATA GR3/1.1,-1.46,0.64/
C
C Translational and Rotational Limits
C
      DATA AMX30/10./,BMX3/1./,AMX3S/20./
C
C Augmented Turbulence Parameters
C
      DATA G1D0,G1D1,G1N0,G1N1,G1N2
     +    /25.0,12.5,2.5,12.0,14.4/
      DATA XTO,XT2O/2*0.0/,WGUSTO/0.0/,ACZT/0.0/
      DATA GT2/0.8/

      RETURN
      END
