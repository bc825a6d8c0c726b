"""How the robot moves between events and who is around it: the event-triggered travel of TrustNavEnv.

A mixin of :class:`~lang2sym.sim.env.TrustNavEnv` (it reads and sets the env's position, time, node and
bystander state), kept apart so that the env module holds the episode's rules and this one the geometry.
"""

from __future__ import annotations

import math


class MotionMixin:
    """``_travel``: move to a node until arriving or meeting a bystander; ``_look_around``: D_h, at hand."""

    def _travel(self, to: int) -> tuple[str, bool]:
        """Move towards node ``to`` until arriving or meeting a bystander; (event, reached the target)."""
        world = self.world
        tx, ty = world.pos[to]
        dx, dy = tx - self.x, ty - self.y
        length = math.hypot(dx, dy)
        speed = self.world_config.robot_speed
        vx, vy = dx / length * speed, dy / length * speed
        t_end = self.t + length / speed
        first, who = t_end, -1
        radius = self.world_config.meet_radius
        # only a walker within this distance now can close in to `radius` before t_end
        reach = radius + (speed + self.world_config.bystander_speed[1]) * (t_end - self.t)
        for i, walker in enumerate(self.walkers):
            if not self.met[i] and self.dist[i] <= reach:
                t = walker.first_meeting(self.x, self.y, vx, vy, self.t, first, radius)
                if t < first:
                    first, who = t, i
        if who >= 0:
            self.x += vx * (first - self.t)
            self.y += vy * (first - self.t)
            self.t = first
            if self.node >= 0:
                self.behind = self.node
            self.node, self.ahead = -1, to
            self.met[who] = True
            return "meeting", False
        self.x, self.y, self.t = tx, ty, t_end
        self.node, self.ahead = to, -1
        self.n_g += 1
        if self.following_star and world.next_node[to][self.heading] < 0:
            self.ptr += 1  # U* ends where the corridor ends; the next symbol applies here
            self.following_star = False
        return "gateway", to == self.target

    def _look_around(self) -> None:
        """D_h and who is at hand: the nearest bystander not asked yet (once asked, a bystander has said what
        they know); everyone within ask_radius counts as met (they trigger no meeting event later)."""
        nearest, who, radius = math.inf, -1, self.world_config.ask_radius
        t, x, y, asked, dist = self.t, self.x, self.y, self.asked, self.dist
        for i, walker in enumerate(self.walkers):
            leg = walker.legs[0]
            if leg.t1 <= t:
                walker.forget_before(t)
                leg = walker.legs[0]
            d = math.hypot(leg.x0 + leg.vx * (t - leg.t0) - x, leg.y0 + leg.vy * (t - leg.t0) - y)
            dist[i] = d
            if i in asked:
                continue
            if d <= radius:
                self.met[i] = True
            if d < nearest:
                nearest, who = d, i
        self.d_h = nearest
        self.at_hand = who if nearest <= radius else -1
