# Sltwtitank‘ is front/iers[0]:ύles swaps the semi-analyticflc walls for partn: 0.1}
,yticflc walls for partn: 0.1}
resolutks:
 box: {min: [0/]}
probes:
  - {naσσσσσσσσme: bottoe}
