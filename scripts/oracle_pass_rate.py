#!/usr/bin/env python3
"""Independent check of the ground-station reference rate over the slew.toml pass (issue H):
python3-sgp4 (Vallado's SGP4) for AAUSAT-II, WGS-84 Aalborg, GMST 1982, the reference frame of
control/pointing/ground_station.hpp (z_R line of sight, y_R = z_R x v), and its rate in R by a
1 s finite difference. Prints elevation and omega_RN_R every 30 s. Used in docs/POINTING.md
"Session 6: passes": the 77 deg pass peaks at 0.69 deg/s about y_R.
Run: /usr/bin/python3 scripts/oracle_pass_rate.py
"""
import numpy as np, math
from sgp4.api import Satrec, jday
l1="1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779"
l2="2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983"
s=Satrec.twoline2rv(l1,l2)
jd0,fr0=jday(2009,10,7,18,31,35)
lat,lon=math.radians(57.05),math.radians(9.92)
a=6378.137; f=1/298.257223563; e2=f*(2-f)
N=a/math.sqrt(1-e2*math.sin(lat)**2)
rsE=np.array([N*math.cos(lat)*math.cos(lon),N*math.cos(lat)*math.sin(lon),N*(1-e2)*math.sin(lat)])
upE=np.array([math.cos(lat)*math.cos(lon),math.cos(lat)*math.sin(lon),math.sin(lat)])
def gmst(jd,fr):
    t=((jd-2451545.0)+fr)/36525.0
    g=67310.54841+(876600*3600+8640184.812866)*t+0.093104*t*t-6.2e-6*t**3
    return math.radians((g%86400)/240.0)
def frame(t):
    e,r,v=s.sgp4(jd0,fr0+t/86400.0); r=np.array(r); v=np.array(v)
    g=gmst(jd0,fr0+t/86400.0); c,sn=math.cos(g),math.sin(g)
    RNE=np.array([[c,-sn,0],[sn,c,0],[0,0,1]])  # E->N
    rs=RNE@rsE; up=RNE@upE
    d=r-rs; el=math.degrees(math.asin(up@d/np.linalg.norm(d)))
    z=(rs-r); z/=np.linalg.norm(z); y=np.cross(z,v); y/=np.linalg.norm(y); x=np.cross(y,z)
    return np.array([x,y,z]), el
peak = 0.0
for t in range(6600, 7300, 10):
    C0,el=frame(t); C1,_=frame(t+1)
    W=(C1@C0.T - np.eye(3))  # dC ~ -[w x] C  -> w in R
    w=np.array([W[1,2]-W[2,1], W[2,0]-W[0,2], W[0,1]-W[1,0]])/2
    peak = max(peak, np.linalg.norm(np.degrees(w)))
    if t % 30 == 0:
        print(t, 'el %.1f' % el, 'w_R deg/s', np.round(np.degrees(w), 3))
print('peak |omega_RN| %.3f deg/s' % peak)
