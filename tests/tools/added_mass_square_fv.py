# Reference for BodyCases.LightSquareGetsThePotentialFlowAddedMass: run with python3; prints
# m_a / (rho (s/2)^2) for the rising-square-2d tank at 8, 16, 32 cells per side (4.58, 4.68,
# 4.74; the same solver in a large box gives 4.51, 4.60, 4.67 against Newman's 4.754, so the
# tank adds 1.5%: 4.826).
# Potential-flow added mass (vertical) of a square in a tank, finite volumes on a cell grid.
# Fluid: box [0,W]x[0,H]; floor and side walls Neumann (no flux); free surface z=H: phi=0
# (impulsive start); square of side s centred at (xc,zc), dphi/dn_b = n_bz (unit upward speed).
import numpy as np, scipy.sparse as sp, scipy.sparse.linalg as sla, sys
def added_mass(W,H,s,xc,zc,hh,top='dirichlet',sides='neumann',axis='z'):
    nx,nz=int(round(W/hh)),int(round(H/hh))
    xcen=(np.arange(nx)+0.5)*hh; zcen=(np.arange(nz)+0.5)*hh
    X,Z=np.meshgrid(xcen,zcen,indexing='ij')
    solid=(np.abs(X-xc)<s/2)&(np.abs(Z-zc)<s/2)
    idx=-np.ones((nx,nz),int); fl=~solid; idx[fl]=np.arange(fl.sum())
    N=fl.sum(); rows=[];cols=[];vals=[]; b=np.zeros(N); diag=np.zeros(N)
    bodyfaces=[]  # (cell index, n_b component along axis)
    for (di,dj) in [(1,0),(-1,0),(0,1),(0,-1)]:
        I,J=np.nonzero(fl); c=idx[I,J]; I2,J2=I+di,J+dj
        inside=(I2>=0)&(I2<nx)&(J2>=0)&(J2<nz)
        # neighbour fluid
        m=inside.copy(); m[inside]&=fl[I2[inside],J2[inside]]
        rows+=list(c[m]); cols+=list(idx[I2[m],J2[m]]); vals+=[1.0]*m.sum(); np.add.at(diag,c[m],-1.0)
        # neighbour solid: flux = grad phi . n_out_cell = -(n_b . e_axis) with n_b=-(di,dj)
        ms=inside.copy(); ms[inside]&=solid[I2[inside],J2[inside]]
        nb=-np.array([di,dj]); comp=nb[0] if axis=='x' else nb[1]
        np.add.at(b,c[ms],-(-comp)*hh)  # move to rhs: sum fluxes=0 -> A phi = -known flux
        bodyfaces+= [(cc,comp) for cc in c[ms]]
        out=~inside
        if dj==1: # top boundary
            mo=out
            if top=='dirichlet': np.add.at(diag,c[mo],-2.0)
        elif di!=0 and sides=='dirichlet':
            np.add.at(diag,c[out],-2.0)
        elif dj==-1 and sides=='dirichlet':
            np.add.at(diag,c[out],-2.0)
    A=sp.csr_matrix((vals+list(diag),(rows+list(range(N)),cols+list(range(N)))),shape=(N,N))
    phi=sla.spsolve(A.tocsc(),b)
    bf=np.array(bodyfaces); ma=-sum(phi[int(c)]*comp*hh for c,comp in bf)
    return ma
if __name__=='__main__':
    s=0.05; a=s/2; rho=1000
    for n in [8,16,32]:
        hh=s/n
        tank=added_mass(0.6,0.4,s,0.3,0.2,hh)
        print(n,'tank',tank*rho/(rho*a*a),flush=True)
