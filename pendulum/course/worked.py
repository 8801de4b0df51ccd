r"""Worked solutions in words and equations, for the answer key (:mod:`pendulum.course.answer_key`).

One Markdown text per exercise (``$...$`` and ``$$...$$`` for equations): the reasoning a lecturer writes on
the board, with Table 1's numbers ($m_a = 1$ kg, $m_1 = m_2 = 2$ kg, $l_1 = l_2 = 1$ m, $g = 9.98$ m/s²) where
the exercise uses them. The bank's code solution and its expected value are printed beside it by the answer
key; these texts are the part a student could write on paper. The derivation exercises (02.3, 09.2) are
derived in full. An exercise missing here is shown with its bank ``explanation`` only
(``tests/course/test_answer_key.py`` asks for every one).
"""

__all__ = ["WORKED"]

WORKED = {
    "00.1": r"""
Motor 1 acts between the cart and bar 1: bar 1 receives $-M_1$ (eq. 20) and starts to turn clockwise,
$\ddot\gamma_1 < 0$, so its centre starts towards $-x$. No external force is horizontal ($F_k = F_{ex} = 0$), so
the system's horizontal momentum stays zero and its mass centre does not accelerate:
$$\sum_i m_i\,\ddot x_{G_i} = F_k + F_{ex} = 0 .$$
The bars' mass goes towards $-x$, so the cart goes towards **$+x$**.
""",
    "00.2": r"""
Eq. 16 gives the bar's moment of inertia about its centre; the parallel-axis theorem moves it to the end A,
a distance $l_1/2$ away:
$$J_A = \frac{m_1 l_1^2}{12} + m_1\left(\frac{l_1}{2}\right)^2 = \frac{m_1 l_1^2}{3} = \frac{2}{3}\ \mathrm{kg\,m^2}.$$
""",
    "01.1": r"""
B moves with the cart and on a circle about A:
$\vec v_B = \dot x\,\hat\imath + l_1\dot\gamma_1(\cos\gamma_1\,\hat\imath + \sin\gamma_1\,\hat\jmath)$. Its $x_0$
component vanishes when
$$\dot\gamma_1 = -\frac{\dot x}{l_1\cos\gamma_1} = -\frac{0.5}{1\cdot\cos(\pi/3)} = -1\ \mathrm{rad/s}:$$
bar 1 turns clockwise and B moves straight along $y_0$.
""",
    "01.3": r"""
With the cart at rest, $\vec v_B = l_1\dot\gamma_1(\cos\gamma_1, \sin\gamma_1)$ and
$\vec v_E = \vec v_B + l_2\dot\gamma_2(\cos\gamma_2, \sin\gamma_2)$. At $\gamma_1 = \gamma_2 = \pi/2$ both terms
point along $y_0$:
$$|\vec v_E| = l_1\dot\gamma_1 + l_2\dot\gamma_2 = 1 + 1 = 2\ \mathrm{m/s}.$$
""",
    "01.2": r"""
The turn moves B at $l_1\dot\gamma_1(\cos\gamma_1, \sin\gamma_1)$, so B's velocity along $x_0$ is
$$v_{B,x} = \dot x + l_1\cos\gamma_1\,\dot\gamma_1 .$$
With $\dot x = 0.5 > 0$ and $\cos(\pi/3) = 0.5 > 0$ it vanishes only for $\dot\gamma_1 < 0$ ($-1$ rad/s, exercise
01.1): **bar 1 turns clockwise**, its turn carrying B towards $-x$, against the cart.
""",
    "02.1": r"""
$M_{jk} = \sum_i \left(m_i\,\vec v^{\,j}_{G_i}\cdot\vec v^{\,k}_{G_i} + J_i\,\vec w^{\,j}_i\cdot\vec w^{\,k}_i\right)$.
Only bar 2 moves with both $\dot\gamma_1$ (through B) and $\dot\gamma_2$, and its angular velocity
$\dot\gamma_2\,\hat k$ has no $\dot\gamma_1$ part, so (Table 2)
$$M_{\gamma_1\gamma_2} = m_2\, l_1(\cos\gamma_1, \sin\gamma_1)\cdot\frac{l_2}{2}(\cos\gamma_2, \sin\gamma_2)
= \frac{m_2 l_1 l_2}{2}\cos(\gamma_1 - \gamma_2).$$
""",
    "02.2": r"""
At $\gamma_1 = \pi/2$, $\gamma_2 = 0$: $M_{x\gamma_1} = (m_1/2 + m_2)\,l_1\cos\gamma_1 = 0$ and
$M_{\gamma_1\gamma_2} = \tfrac12 m_2 l_1 l_2\cos(\gamma_1 - \gamma_2) = 0$. At rest $f$ is gravity alone:
$f_x = 0$, $f_{\gamma_2} = -\tfrac12 m_2 g l_2\sin\gamma_2 = 0$, $f_{\gamma_1} = -(m_1/2 + m_2)\,g l_1$. The $x$ and
$\gamma_2$ rows couple only $\ddot x$ and $\ddot\gamma_2$ with a zero right side, so $\ddot x = \ddot\gamma_2 = 0$;
the $\gamma_1$ row is
$$\left(\frac{m_1}{3} + m_2\right) l_1^2\,\ddot\gamma_1 = -\left(\frac{m_1}{2} + m_2\right) g\, l_1
\quad\Rightarrow\quad \ddot\gamma_1 = -\frac{3 \cdot 9.98}{8/3} = -11.23\ \mathrm{rad/s^2}.$$
""",
    "02.3": r"""
**By hand, with the Gibbs function.** Frames: the arm A turns by $\alpha$ about the vertical $\hat z$
($\omega_a = \dot\alpha$); the bar B turns by $\beta$ about the arm's axis $\hat a_x$ ($\omega_b = \dot\beta$),
hinged at the tip P, $L$ from the axis, and hangs with its centre G at $-\tfrac{l}{2}\hat b_z$ from P. With
$\hat b_y = \cos\beta\,\hat a_y + \sin\beta\,\hat a_z$ and $\hat b_z = -\sin\beta\,\hat a_y + \cos\beta\,\hat a_z$:

*Positions and partial velocity.* In the arm's frame
$\vec r_G = \left(L,\ \tfrac{l}{2}\sin\beta,\ -\tfrac{l}{2}\cos\beta\right)$, and the partial velocity of G for
$\omega_b$ is $\vec v^{\,b}_G = \tfrac{l}{2}\hat b_y$; the bar's angular velocity is
$\vec\omega_B = \omega_b\,\hat b_x + \omega_a\sin\beta\,\hat b_y + \omega_a\cos\beta\,\hat b_z$.

*Acceleration of G* (rotating frame, $\vec\Omega = \omega_a\hat a_z$:
$\vec a = \ddot{\vec r}_{rel} + 2\vec\Omega\times\dot{\vec r}_{rel} + \dot{\vec\Omega}\times\vec r + \vec\Omega\times(\vec\Omega\times\vec r)$),
projected on $\hat b_y$ (the $\omega_b^2$ terms cancel):
$$\vec a_G\cdot\hat b_y = \frac{l}{2}\dot\omega_b + L\cos\beta\,\dot\omega_a - \frac{l}{2}\,\omega_a^2\sin\beta\cos\beta .$$

*The Gibbs function's derivative.* Translation: $\partial S_t/\partial\dot\omega_b = m\,\vec a_G\cdot\vec v^{\,b}_G$.
Rotation, with $I = \operatorname{diag}(I_1, I_1, 0)$ in the bar's frame, $I_1 = ml^2/12$:
$S_r = \tfrac12\vec\alpha\cdot I\vec\alpha + \vec\alpha\cdot(\vec\omega\times I\vec\omega)$ and only
$\alpha_x = \dot\omega_b$ holds $\dot\omega_b$, so
$\partial S_r/\partial\dot\omega_b = I_1\dot\omega_b + (\vec\omega\times I\vec\omega)_x = I_1\dot\omega_b - I_1\omega_a^2\sin\beta\cos\beta$.
Together:
$$\frac{\partial S}{\partial\dot\omega_b} = \frac{ml^2}{3}\dot\omega_b + \frac{mLl}{2}\cos\beta\,\dot\omega_a - \frac{ml^2}{3}\,\omega_a^2\sin\beta\cos\beta .$$

*Generalized force.* Gravity $-mg\hat z$ at G: $Q_\beta = \vec v^{\,b}_G\cdot(-mg\hat z) = -\tfrac{mgl}{2}\sin\beta$;
the arm's torque $\tau$ does nothing in $\beta$.

*Result.* $\partial S/\partial\dot\omega_b = Q_\beta$, with the acceleration terms on the left of $M\dot u = f$:
$$f_\beta = \frac{ml^2}{3}\,\omega_a^2\sin\beta\cos\beta - \frac{mgl}{2}\sin\beta .$$
The first term is the arm's turning flinging the bar outwards; it is the one lost if $S$ is taken as
$\tfrac12\dot u^\top M\dot u$, and $ml^2/4$ instead of $ml^2/3$ in it is the bar taken as a point mass.
""",
    "02.4": r"""
Gibbs-Appell's equation for $\beta$ is $\partial S/\partial\dot\omega_b = Q_\beta$. Take 02.3's result and move
every term free of accelerations to the right:
$$\frac{m l^2}{3}\dot\omega_b + \frac{m L l}{2}\cos\beta\,\dot\omega_a
= Q_\beta + \frac{m l^2}{3}\,\omega_a^2\sin\beta\cos\beta .$$
Only the weight does work on $\beta$ (the motor's torque acts on the arm): $G$'s partial velocity in $\omega_b$ is
$\tfrac{l}{2}$ along the bar's turning direction, so $Q_\beta = -\tfrac{m g l}{2}\sin\beta$ and
$$f_\beta = \frac{m l^2}{3}\,\omega_a^2\sin\beta\cos\beta - \frac{m g l}{2}\sin\beta .$$
The first term is the arm's turning flinging the bar out; `GibbsAppellMethod`'s `forcing[1]` is the same.
""",
    "03.1": r"""
At rest $T = 0$. With $V = 0$ at the rail's height, bar 1 horizontal puts CM1 at the rail's height and B on it;
CM2 hangs $l_2/2$ below B:
$$E = V = -m_2 g\frac{l_2}{2} = -2 \cdot 9.98 \cdot 0.5 = -9.98\ \mathrm{J}.$$
""",
    "03.2": r"""
No horizontal external force and no initial momentum: the momentum stays zero, the dampers take energy until
nothing moves, and the only rest state without loads is hanging. So the dampers take
$$E_0 - E_{\text{hanging}} = 0 - \left(-m_1 g\frac{l_1}{2} - m_2 g\left(l_1 + \frac{l_2}{2}\right)\right)
= 9.98 + 29.94 = 39.92\ \mathrm{J}$$
($E_0 = 0$: both bars horizontal at the rail's height, at rest).
""",
    "03.3": r"""
Horizontal momentum is conserved and zero, so the mass centre stays at
$$x_G = \frac{m_a\cdot 0 + m_1\, l_1/2 + m_2\,(l_1 + l_2/2)}{m_a + m_1 + m_2} = \frac{1 + 3}{5} = 0.8\ \mathrm{m}.$$
Hanging at rest every centre is under the cart, so the cart ends at $x = x_G = 0.8$ m.
""",
    "03.4": r"""
*A design, not a value: any setting that meets both bounds is right.* Read section 2's table over the same 5 s:
SciPy's defaults (RK45, $10^{-3}$) cost about 660 evaluations but lose 2 % of the energy; DOP853 at $10^{-12}$ keeps
the drift near $10^{-12}$ for about 9000. A higher-order method buys digits cheaper: DOP853 with
$\mathrm{rtol} = 10^{-8}$, $\mathrm{atol} = 10^{-10}$ drifts by about $10^{-8}$ for about 3500 evaluations, inside
$10^{-6}$ and 5000. The check integrates the setting and says which bound it misses.
""",
    "04.1": r"""
Once the bars are still relative to the cart, all three bodies accelerate together. The only horizontal external
force is $F_{ex}$ (torques, springs and dampers act in pairs inside the system):
$$\ddot x \to \frac{F_{ex}}{m_a + m_1 + m_2} = \frac{10}{5} = 2\ \mathrm{m/s^2}.$$
""",
    "04.2": r"""
Impulse and momentum from rest: $(m_a + m_1 + m_2)\,\dot x_G = F_{ex}\,t$, and settled, every point moves at
$\dot x = \dot x_G = 10 \cdot 30/5 = 60$ m/s. The torques work only while their angles turn and $F_{ey}$ only while
E moves vertically: neither does now. So $P = F_{ex}\dot x = 10 \cdot 60 = 600$ W.
""",
    "04.3": r"""
In the cart's frame each body feels $-m_i a$ at its centre, $a = F_{ex}/(m_a + m_1 + m_2) = 2$ m/s². About the
joint A, for the chain hanging, the horizontal forces turn it by
$$F_{ex}(l_1 + l_2) - a\left(m_1\frac{l_1}{2} + m_2\left(l_1 + \frac{l_2}{2}\right)\right) = 20 - 8 = 12\ \mathrm{N\,m}$$
towards $+x$: the tip force pulls harder than the inertial forces hold back, and the chain settles with E
**ahead** of the cart (the springs, gravity and $F_{ey}$ decide how far, not which side).
""",
    "04.4": r"""
*A design, not a value: any dampers that meet both bounds are right.* The bars fall about 2.8 rad from upright to
the statics' equilibrium. With $b_1 = b_2 = 5$ the lightest mode of the linearisation about it has a damping
ratio of 0.12: the bars swing far past (about 1.8 rad) and ring for about 6.5 s. With $b_1 = b_2 = 80$ they
hardly overshoot but creep (slowest mode $-0.54$ 1/s, about 7.7 s). In between, $b_1 = 30$, $b_2 = 10$ (the first
joint carries both bars) settles in about 1.8 s, bar 2 swinging 0.37 rad past. The check simulates the design.
""",
    "05.1": r"""
Measure each candidate on one revolution of both reference motions: both come within 15° of full extension
(section 3), the loads agree within 1 % (section 4), and eq. (23) gives both the same $x(t)$ and
$\gamma_1(t)$ with $\gamma_2$ constant. What differs is **bar 2 above its joint** in simulation 2: an inverted
pendulum on a moving support, whose errors grow faster (section 6's growth rates).
""",
    "05.2": r"""
$F_k$ is the only horizontal external force, so $F_k = \sum_i m_i\,a_{x,i}$. By eq. (23), $B_x = C_1 + R\cos\omega t$,
the cart is at $x = B_x - s$ with $s = \sqrt{l_1^2 - R^2\sin^2\omega t}$, bar 1's centre at $x + s/2$, and bar 2
translates with B. At $t = 0$: $a_B = -R\omega^2 = -0.5$, $\ddot s = -R^2\omega^2/l_1 = -0.25$, so
$a_{cart} = a_B - \ddot s = -0.25$ and $a_{1} = a_{cart} + \ddot s/2 = -0.375$ m/s²:
$$F_k = m_a a_{cart} + m_1 a_1 + m_2 a_B = -0.25 - 0.75 - 1 = -2\ \mathrm{N}.$$
""",
    "05.4": r"""
Statics: $M_2$ holds bar 2 about B against its weight's moment, $M_1$ holds both bars about A; bar $i$ receives
$-M_i$ (eqs. 20-21):
$$M_2 = -m_2 g\frac{l_2}{2} = -9.98\ \mathrm{N\,m},\qquad
M_1 = -\left(m_1 g\frac{l_1}{2} + m_2 g\left(l_1 + \frac{l_2}{2}\right)\right) = -39.92\ \mathrm{N\,m}.$$
""",
    "05.5": r"""
Bar 2 translates with B (its angle is fixed), so about B:
$M_2 = -m_2 g\frac{l_2}{2}\sin\gamma_2 + m_2\frac{l_2}{2}R\omega^2\cos(\omega t - \gamma_2)$. The ripple's peak
reaches the gravity term when
$$\omega^* = \sqrt{\frac{g\sin\gamma_2}{R}} = \sqrt{\frac{9.98\sin(\pi/4)}{0.5}} = 3.76\ \mathrm{rad/s}.$$
""",
    "06.1": r"""
Upright, gravity's stiffness is negative in both angles: each bar gives a real pair $\pm\lambda$
($\pm 8.75$ and $\pm 4.00$ 1/s for Table 1), and the free cart a double zero. So **2** eigenvalues have a positive
real part: one for each way the pendulum can fall.
""",
    "06.2": r"""
The push accelerates the foot A towards $+x$; bar 1's top lags behind, so bar 1 tips with its top towards $-x$:
**$\gamma_1$ grows**. Its top is bar 2's foot B, which therefore moves towards $-x$ while bar 2's own top lags:
bar 2 tips the other way, **$\gamma_2$ falls**. (By the upright mass matrix, $M_0\,\ddot q = \hat e_x$ gives
$\ddot q \propto (7, 9, -3)$ for Table 1.) This is why the gains on $\gamma_1$ and $\gamma_2$ have opposite signs.
""",
    "06.3": r"""
In a steady state nothing accelerates, so the net horizontal force is zero: $F_k = -F_d$. At rest with the cart
not accelerating, the bars balance only upright, so every entry of $Y - X_d$ but $x - 1$ is zero, and
$$-K_x(x - 1) = -F_d \quad\Rightarrow\quad x - 1 = \frac{F_d}{K_x} = \frac{1\ \mathrm{N}}{1\ \mathrm{N/m}} = 1\ \mathrm{m}.$$
""",
    "06.4": r"""
*A design, not a value: any $Q$, $R$ that meets the specification is right.* Start from $Q = I$, $R = 1$, and
read what fails: the slowest closed-loop pair ($-0.33 \pm 0.30j$) is the cart creeping back, far too slow for
2 s. By $|K_x| = \sqrt{q_x/R}$ the cart's weight sets how hard the cart is pulled back, so raise $q_x$ (or lower
$R$) until the slow pair moves left of about $-2$ 1/s; each step raises the peak force, so stop before it reaches
50 N, and keep the excursion on the rail. Weighting the rates ($q_{\dot x}$) damps the cart's return without
much more force. The check runs the design on the nonlinear model and says which requirement fails.
""",
    "07.1": r"""
With absolute angles, turning $\gamma_1$ alone turns bar 1 about A and carries the four bars beyond along
without turning them, each like a point mass at distance $l_1$:
$$M_{\gamma_1\gamma_1} = \frac{m_1 l_1^2}{3} + (m_2 + m_3 + m_4 + m_5)\,l_1^2 = \frac23 + 8 = 8.67\ \mathrm{kg\,m^2}.$$
""",
    "07.3": r"""
Momentum (free cart): $(m_a + m_1)\ddot x + m_1\frac{l_1}{2}\ddot\gamma = 0$. Moments about A, the foot
accelerating: $\frac{m_1 l_1^2}{3}\ddot\gamma + m_1\frac{l_1}{2}\ddot x = -m_1 g\frac{l_1}{2}\gamma$. Eliminating
$\ddot x$:
$$\omega^2 = \frac{m_1 g l_1/2}{m_1 l_1^2/3 - (m_1 l_1/2)^2/(m_a + m_1)} = \frac{9.98}{2/3 - 1/3} = 29.94,
\qquad \omega = 5.47\ \mathrm{rad/s}.$$
""",
    "07.4": r"""
Upright and at rest, gravity has no moment about A and nothing is centripetal. With $H$ the cart's push on the
bar's foot: $m_1 a_G = H$, $\frac{m_1 l_1^2}{12}\ddot\gamma = H\frac{l_1}{2}$ about the centre, and
$a_G = \ddot x + \frac{l_1}{2}\ddot\gamma$ (the foot moves with the cart), so $a_G = \ddot x/4$ and
$$F_k = \left(m_a + \frac{m_1}{4}\right)\ddot x \quad\Rightarrow\quad \ddot x = \frac{1}{1.5} = 0.667\ \mathrm{m/s^2}.$$
""",
    "07.5": r"""
Upright the mass matrix is the hanging one with the sign of its coupling entry $m_1 l_1/2$ flipped, which enters
the effective inertia squared, and gravity's stiffness $m_1 g l_1/2$ changes sign. So 07.3's swing $\pm i\omega$
becomes the real pair $\pm\lambda$ with
$$\lambda = \omega = 5.47\ \mathrm{1/s}:$$
the bar falls away at the rate it swings hanging.
""",
    "08.1": r"""
With the cart's motion prescribed, the bar is a pendulum on a moving pivot; its stability is that of a fixed
pivot. About the pivot, near upright, $\frac{ml^2}{3}\ddot\theta = mg\frac{l}{2}\theta$, so errors grow like
$e^{\lambda t}$ with
$$\lambda = \sqrt{\frac{3g}{2l}} = \sqrt{\frac{3 \cdot 9.98}{2}} = 3.87\ \mathrm{1/s}.$$
""",
    "08.3": r"""
Near upright without feedback the fastest mode grows like $e^{\lambda t}$, $\lambda = 8.75$ 1/s (the largest
eigenvalue of 06's upright $A$). From $10^{-9}$ to $0.1$ rad is a factor $10^8$:
$$t = \frac{\ln 10^8}{\lambda} = \frac{18.42}{8.75} = 2.1\ \mathrm{s}.$$
""",
    "08.4": r"""
Without dampers $E$ changes only by the work of the loads, and at rest at both ends $E$ is potential only. Bar
1's centre rises from $-l_1/2$ to $+l_1/2$, bar 2's from $-(l_1 + l_2/2)$ to $+(l_1 + l_2/2)$:
$$W = m_1 g l_1 + m_2 g(2l_1 + l_2) = 19.96 + 59.88 = 79.84\ \mathrm{J}.$$
""",
    "09.2": r"""
**By hand, with the Gibbs function, for the motion in the robot's plane** (forward speed $v$, pitch $\theta$ from
the vertical, positive forwards; the wheels' angles measured from the heading frame, so each wheel spins at
$v/r$). Upright ($\theta = 0$) and at rest, nothing is centripetal and every velocity-dependent term of $S$
vanishes; the body's centre, $l$ above the axle, accelerates at $\dot v + l\ddot\theta$, each wheel at $\dot v$
with spin acceleration $\dot v/r$:
$$S = \tfrac12 m_b(\dot v + l\ddot\theta)^2 + \tfrac12 I_y\ddot\theta^2 + 2\left(\tfrac12 m_w\dot v^2 + \tfrac12 J_a\frac{\dot v^2}{r^2}\right).$$
*Generalized forces.* Each motor puts $\tau$ on its wheel and $-\tau$ on the body; its power is
$\tau(v/r - \dot\theta)$, so $Q_v = 2\tau/r$ and $Q_\theta = -2\tau$ (gravity has no arm upright).
*Equations* $\partial S/\partial\dot v = Q_v$, $\partial S/\partial\ddot\theta = Q_\theta$:
$$\begin{bmatrix} a & c\\ c & b\end{bmatrix}\begin{bmatrix}\dot v\\ \ddot\theta\end{bmatrix}
= \begin{bmatrix} 2\tau/r\\ -2\tau\end{bmatrix},\qquad a = m_b + 2m_w + \frac{2J_a}{r^2},\ b = I_y + m_b l^2,\ c = m_b l .$$
With the robot's values ($m_b = 4$, $m_w = 0.5$ kg, $J_a = 0.0025$ kg m², $r = 0.1$, $l = 0.2$ m,
$I_y = 0.06$ kg m²): $a = 5.5$ kg, $b = 0.22$ kg m², $c = 0.8$ kg m, and for $\tau = 0.5$ N m,
$$\dot v = \frac{b\,(2\tau/r) + c\,(2\tau)}{ab - c^2} = \frac{2.2 + 0.8}{0.57} = 5.26\ \mathrm{m/s^2},\qquad
\ddot\theta = \frac{-a\,(2\tau) - c\,(2\tau/r)}{ab - c^2} = -23.7\ \mathrm{rad/s^2}:$$
the wheels drive forward and the reaction tips the body back. (The cart estimate $2\tau/(r\,a)$ is the bracket
to start from; the coupling $c$ raises it.)
""",
    "09.3": r"""
Linearized upright at rest with no torque, the forward equation has no stiffness: $a\dot v = -c\,\ddot\theta$.
Into the pitch equation $c\,\dot v + b\,\ddot\theta = m_b g l\,\theta$:
$$\left(b - \frac{c^2}{a}\right)\ddot\theta = m_b g l\,\theta,\qquad
\lambda = \sqrt{\frac{m_b g l}{b - c^2/a}} = \sqrt{\frac{7.848}{0.1036}} = 8.70\ \mathrm{1/s}$$
(with 09.2's $a$, $b$, $c$): faster than on a fixed axle, because the wheels roll back as the body falls.
""",
    "09.4": r"""
At rest, $\dot y = v\sin\psi$ linearizes to $\dot y = 0$: no input reaches $y$, so the rank is **5**. At speed
$v_0$ the linearization has $\dot y = v_0\psi$ and the heading is steered by the torque difference, so $y$ is
reached through $\psi$: rank **6**. The sideways position is reachable only by driving: the rolling constraint
is non-holonomic (its Lie bracket points sideways, Chow's theorem), but the linearization at rest cannot see it.
""",
    "09.1": r"""
Write the three rolling constraints: the left and right wheels' forward ones,
$\dot x\cos\psi + \dot y\sin\psi \mp d\,\dot\psi = r\dot\varphi_{L,R}$, and the sideways one,
$\dot x\sin\psi - \dot y\cos\psi = 0$. Their coefficients turn with $\psi$, except in one combination:
right minus left,
$$2d\,\dot\psi - r(\dot\varphi_R - \dot\varphi_L) = 0 ,$$
has constant coefficients, so it is the rate of $h = 2d\,\psi - r(\varphi_R - \varphi_L)$ and integrates to
$\psi = r(\varphi_R - \varphi_L)/(2d) + \text{const}$: the **difference**. The sum and the sideways constraint
do not integrate: their directions and their Lie brackets reach five of the six directions (the Frobenius test).
""",
    "10.1": r"""
The motor turns $K_g$ times faster than the pinion of radius $r$: $\omega_m = K_g\dot x/r$, so its back-EMF is
$K_g K_m\dot x/r$ volts against the supply. The force per volt is $\eta_g K_g\eta_m K_t/(R_m r)$, hence
$$F = \frac{\eta_g K_g \eta_m K_t}{R_m r}\left(V - \frac{K_g K_m}{r}\dot x\right),\qquad
b = \frac{\eta_g\eta_m K_g^2 K_t K_m}{R_m r^2} = \frac{16\cdot 0.1\cdot 0.1}{1\cdot 0.025^2} = 256\ \mathrm{N\,s/m}$$
for `RIG`: a viscous damper on the cart, folded into the plant's $A$ matrix.
""",
    "10.3": r"""
One count is $q = 2\pi/4096$ rad. Two successive counts differ by a whole number of counts, so their difference
over the sample time $T = 5$ ms is a multiple of
$$\frac{q}{T} = \frac{2\pi}{4096 \cdot 0.005} = 0.307\ \mathrm{rad/s}.$$
A bar at rest reads $0$ or $\pm 0.307$ rad/s, nothing between: multiplied by the speed gains, a single count's
flicker is a voltage step larger than the amplifier's range.
""",
    "10.2": r"""
Sampled at $T = 50$ ms with one sample of delay, each correction acts on a state 50 to 100 ms old and is held for
$T$. The fastest unstable motion of the bars grows by a factor $e$ in about $1/\lambda \approx 0.14$ s, so the loop
acts late by a large fraction of that time. The sampled loop's eigenvalues (ZOH discretization with the delay in
the state, the continuous $K$) leave the unit circle at about 35 ms: at 50 ms it is **unstable**. A gain
redesigned for the sample time (`dlqr` on the discretized plant) does better.
""",
    "10.4": r"""
*Run each sample time in turn.* For each $T$ redesign: discretize the voltage-input plant with a zero-order hold,
add the delay to the state, `dlqr`, and a Kalman filter on the counts; then run 8 s of the nonlinear loop from the
tilt and judge it. It balances at 50 ms but not at 100 ms. At 100 ms the linearised loop with exact states is
still stable (section 5's table), but in one sample the fastest unstable motion grows by $e^{7.3 \cdot 0.1}
\approx 2$: after the tilt the voltage hits its 24 V limit and the bars fall. Stable on the linearised plant is not
balanced on the rig. The answer is $T = 0.05$ s.
""",
    "10.5": r"""
*A design, not a value: any $Q$, $R$ that meets the specification is right.* At rest the Kalman filter starts from
the counts with zero speeds, $\hat x_0 = [x_0;\,0]$, so the first voltage is the angle gains times the lean:
$$u_0 = -K\hat x_0 = -(K_{\gamma_1} + K_{\gamma_2})\cdot 0.0524\ \mathrm{rad}.$$
With `default_weights` ($R = 1$) at 20 ms, $K_{\gamma_1} + K_{\gamma_2} = 162 - 427 = -265$ V/rad: $u_0 = 13.8$ V,
over 12 V, though it settles in about 1.9 s. A dearer volt lowers the gains: $R = 7$ gives $177 - 358 = -180$ V/rad,
$u_0 = 9.4$ V, and the cart's pull $|K_x|$ falls from 25 to 10 V/m, so it settles later, in about 3.1 s, inside
4.5 s. The bars' gains cannot fall much further: even the cheapest stabilising gain asks about 7 V. With
$q_x/R$ of 10 or less the cart creeps back too slowly: $Q = I$, $R = 1$ has a closed-loop pole at $|z| = 0.9988$,
a time constant of $-T/\ln|z| = 16$ s, and never settles in 8 s. Too cheap a volt ($R = 10^{-3}$ with the default
$Q$) asks 65 V, bangs between ±24 V and drops the bars. $Q = I$ with $R = 10^{-3}$ is another answer (about
8.6 V, 3.2 s).
""",
    "05.3": r"""
The cart force is the horizontal momentum's rate: $F_k = \sum_i m_i\,\ddot x_{G_i}$ (no other horizontal load acts
in inverse dynamics' $F_k$ row once the motors' torques are internal). Eq. (23) gives $x(t)$ and $\gamma_1(t)$
without $\gamma_2$, so the cart and bar 1 move alike in both simulations. Bar 2 keeps its angle
($\dot\gamma_2 = \ddot\gamma_2 = 0$), so it **only translates** with B: its centre's acceleration is B's, whatever
$\gamma_2$ is. $\gamma_2$ moves where bar 2's centre is, not how it accelerates, so $F_k$ is the same.
""",
    "05.6": r"""
*A design, not a value: any $\omega$ that meets the specification is right.* One revolution takes
$2\pi/\omega \le 3$ s, so $\omega \ge 2\pi/3 = 2.09$ rad/s. Every acceleration of eq. (23) grows like $\omega^2$ and
$F_k$ has no gravity part, so its peak is $\omega^2$ times its peak at 1 rad/s (3.0 N):
$$3.0\,\omega^2 \le 30\ \mathrm{N} \;\Rightarrow\; \omega \le \sqrt{10} = 3.16\ \mathrm{rad/s}.$$
Motor 1 also holds the bars against gravity, and its peak passes 50 N m first, near 2.9 rad/s. Any $\omega$ from
about 2.1 to 2.9 rad/s is right, e.g. 2.5 rad/s.
""",
    "07.2": r"""
With absolute angles, changing $\gamma_1$ alone turns bar 1 about A and carries every bar beyond it along
**without turning them**: each moves like bar 1's tip, at speed $l_1\dot\gamma_1$, whatever the angles. So the
kinetic energy of that motion, $\tfrac12 M_{\gamma_1\gamma_1}\dot\gamma_1^2$, is the same at every state:
$$M_{\gamma_1\gamma_1} = \frac{m_1 l_1^2}{3} + \Big(\sum_{i>1} m_i\Big) l_1^2 .$$
The angles enter $M$ only through $\cos(\gamma_j - \gamma_k)$, between two bars that both turn: off the diagonal.
""",
    "07.6": r"""
*A design, not a value: any $Q$, $R$ that meets the specification is right.* Start from section 5.2's design: it
settles in about 3.7 s but its first force is 32.1 N, above the 30 N limit, because the first instant's force is
$-K\,\delta y_0$, set mostly by the bar gains. $Q = I$ is far too slow (its slowest pole is $-0.28$ 1/s). A softer
pull on the cart ($q_x = 500$) with its speed weighed ($q_{\dot x} = 50$) lowers the first force to about 27 N and
settles in about 4.1 s, within 4.5 s. The check runs the design on the nonlinear model from the 0.05 rad lean.
""",
    "08.2": r"""
*A design, not a value: any $T$ that meets the specification is right.* The cart-pole's swing-up must keep the
cart within $|x| \le 1.2$ m of its start and the force within $|F_k| \le 50$ N. A short swing needs a hard push:
the force of a plan grows roughly like $1/T^2$, and below about 1.2 s it passes 50 N (84 N at 1 s). A long swing
pumps with wide runs of the cart: from about 5 s the cart runs more than 1.2 m out (2.0 m at 6 s). In between,
from about 1.25 s to 4.5 s, the peak force stays near 40-44 N and the cart within about 1.1 m: $T = 1.5$ s.
""",
    "09.5": r"""
*A design, not a value: any ramp time $D$ that meets the specification is right.* To speed up the robot must
lean forward first (its non-minimum-phase response): the faster the command changes, the deeper the lean and
the larger the torque. A step-like $D = 0.1$ s leans about 15 degrees and asks about 1 N m; $D = 2$ s leans 7 degrees
with 0.2 N m. The LQR reaches the speed at most about 1 s after the command ends, so with 4.5 s allowed, $D$ from
about 1.2 s to 4 s passes: $D = 2.5$ s.
""",
}
