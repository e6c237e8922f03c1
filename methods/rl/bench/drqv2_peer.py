"""PyTorch peer of psl-harness's DrQ-v2 learner update, for `psl-harness bench learn --peer`.

One update as the official PyTorch DrQ-v2 agent does it (methods/rl/README.md, "The update"): the critic step on
the clipped double-Q n-step target from the target critic, the encoder trained by the critic loss only, the actor
step on detached features with the just-updated critic (whose weights receive gradients there that the next
critic zero_grad discards, as in the official code), then the Polyak step of the target critic. Random-shift
augmentation (replicate pad 4 + grid_sample) is part of a pixel update here, as in the official agent.
Same networks as methods/rl/drqv2.cc: trunk Linear -> LayerNorm -> tanh (feature 50), ReLU MLP heads, twin Q;
with --critic-layernorm (rl.critic_layernorm) a LayerNorm after each hidden Linear of the Q heads.

Run with Debian's interpreter and python3-torch (apt-get install python3-torch):
  /usr/bin/python3 methods/rl/bench/drqv2_peer.py --mode state --hidden 256 --batch 256 --threads 1 --seconds 5 --json
Prints one line: a JSON object with updates_per_s (--json), or a sentence.
"""
import argparse
import json
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


def trunk(n_in, feature):
    return nn.Sequential(nn.Linear(n_in, feature), nn.LayerNorm(feature), nn.Tanh())


def relu_mlp(n_in, hidden, n_out, layernorm=False):
    def hidden_layer(n):
        norm = [nn.LayerNorm(hidden)] if layernorm else []
        return [nn.Linear(n, hidden)] + norm + [nn.ReLU(inplace=True)]
    return nn.Sequential(*hidden_layer(n_in), *hidden_layer(hidden), nn.Linear(hidden, n_out))


class ConvEncoder(nn.Module):
    """4 x (3x3 conv, 32 channels), strides 2,1,1,1, ReLU; uint8 NCHW in, flat features out."""

    def __init__(self, channels, size):
        super().__init__()
        self.net = nn.Sequential(nn.Conv2d(channels, 32, 3, stride=2), nn.ReLU(), nn.Conv2d(32, 32, 3), nn.ReLU(),
                                 nn.Conv2d(32, 32, 3), nn.ReLU(), nn.Conv2d(32, 32, 3), nn.ReLU())
        side = (size - 3) // 2 + 1 - 6
        self.repr_dim = 32 * side * side

    def forward(self, x):
        return self.net(x / 255.0 - 0.5).flatten(1)


class Actor(nn.Module):
    def __init__(self, repr_dim, action_dim, feature, hidden):
        super().__init__()
        self.trunk = trunk(repr_dim, feature)
        self.policy = relu_mlp(feature, hidden, action_dim)

    def forward(self, z):
        return torch.tanh(self.policy(self.trunk(z)))


class Critic(nn.Module):
    def __init__(self, repr_dim, action_dim, feature, hidden, layernorm):
        super().__init__()
        self.trunk = trunk(repr_dim, feature)
        self.q1 = relu_mlp(feature + action_dim, hidden, 1, layernorm)
        self.q2 = relu_mlp(feature + action_dim, hidden, 1, layernorm)

    def forward(self, z, action):
        h = torch.cat([self.trunk(z), action], dim=-1)
        return self.q1(h), self.q2(h)


def weight_init(m):
    if isinstance(m, nn.Linear):
        nn.init.orthogonal_(m.weight.data)
        m.bias.data.fill_(0.0)
    elif isinstance(m, nn.Conv2d):
        nn.init.orthogonal_(m.weight.data, nn.init.calculate_gain('relu'))
        m.bias.data.fill_(0.0)


def random_shift(x, pad):
    """Integer random shift by up to `pad` pixels with replicated edges, via grid_sample on pixel centres."""
    n, _, h, w = x.shape
    x = F.pad(x, (pad, pad, pad, pad), mode='replicate')
    eps = 1.0 / (h + 2 * pad)
    line = torch.linspace(-1.0 + eps, 1.0 - eps, h + 2 * pad)[:h]
    line = line.unsqueeze(0).repeat(h, 1).unsqueeze(2)
    grid = torch.cat([line, line.transpose(1, 0)], dim=2).unsqueeze(0).repeat(n, 1, 1, 1)
    shift = torch.randint(0, 2 * pad + 1, size=(n, 1, 1, 2), dtype=x.dtype) * (2.0 / (h + 2 * pad))
    return F.grid_sample(x, grid + shift, padding_mode='zeros', align_corners=False)


def sample_action(mu, std, clip):
    """Truncated-normal sample: mu + clip(std * eps), clamped to (-1, 1) with a straight-through gradient."""
    x = mu + torch.clamp(torch.randn_like(mu) * std, -clip, clip)
    return x - x.detach() + torch.clamp(x, -1.0 + 1e-6, 1.0 - 1e-6).detach()


class Learner:
    def __init__(self, a):
        self.pixels = a.mode == 'pixel'
        self.encoder = ConvEncoder(a.channels * a.frame_stack, a.image) if self.pixels else nn.Identity()
        repr_dim = self.encoder.repr_dim if self.pixels else a.state_dim
        self.actor = Actor(repr_dim, a.action_dim, a.feature, a.hidden)
        self.critic = Critic(repr_dim, a.action_dim, a.feature, a.hidden, a.critic_layernorm)
        self.critic_target = Critic(repr_dim, a.action_dim, a.feature, a.hidden, a.critic_layernorm)
        for m in (self.encoder, self.actor, self.critic):
            m.apply(weight_init)
        self.critic_target.load_state_dict(self.critic.state_dict())
        self.encoder_opt = torch.optim.Adam(self.encoder.parameters(), lr=a.lr) if self.pixels else None
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=a.lr)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=a.lr)
        self.tau, self.clip, self.std, self.pad = 0.01, 0.3, a.stddev, 4

    def update(self, obs, action, reward, discount, next_obs):
        obs, next_obs = obs.float(), next_obs.float()
        if self.pixels:
            obs, next_obs = random_shift(obs, self.pad), random_shift(next_obs, self.pad)
        z = self.encoder(obs)
        with torch.no_grad():
            next_z = self.encoder(next_obs)
            next_action = sample_action(self.actor(next_z), self.std, self.clip)
            t1, t2 = self.critic_target(next_z, next_action)
            target = reward + discount * torch.min(t1, t2)
        q1, q2 = self.critic(z, action)
        critic_loss = F.mse_loss(q1, target) + F.mse_loss(q2, target)
        if self.encoder_opt:
            self.encoder_opt.zero_grad(set_to_none=True)
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()
        if self.encoder_opt:
            self.encoder_opt.step()
        z = z.detach()
        p1, p2 = self.critic(z, sample_action(self.actor(z), self.std, self.clip))
        actor_loss = -torch.min(p1, p2).mean()
        self.actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        self.actor_opt.step()
        with torch.no_grad():
            for t, s in zip(self.critic_target.parameters(), self.critic.parameters()):
                t.lerp_(s, self.tau)


def fixed_batch(a):
    """One batch of random data, reused by every update (so only the update is timed)."""
    b = a.batch
    if a.mode == 'pixel':
        c = a.channels * a.frame_stack
        obs = torch.randint(0, 256, (b, c, a.image, a.image), dtype=torch.uint8)
        next_obs = torch.randint(0, 256, (b, c, a.image, a.image), dtype=torch.uint8)
    else:
        obs, next_obs = torch.randn(b, a.state_dim), torch.randn(b, a.state_dim)
    action = torch.rand(b, a.action_dim) * 2 - 1
    return obs, action, torch.randn(b, 1), torch.full((b, 1), 0.99 ** 3), next_obs


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--mode', choices=['state', 'pixel'], default='state')
    p.add_argument('--hidden', type=int, default=256, help='actor/critic hidden units')
    p.add_argument('--batch', type=int, default=256)
    p.add_argument('--threads', type=int, default=1, help='torch intra-op threads')
    p.add_argument('--state-dim', type=int, default=30)
    p.add_argument('--action-dim', type=int, default=7)
    p.add_argument('--feature', type=int, default=50)
    p.add_argument('--image', type=int, default=84, help='pixel frame size (square)')
    p.add_argument('--channels', type=int, default=3, help='channels per frame')
    p.add_argument('--frame-stack', type=int, default=3)
    p.add_argument('--lr', type=float, default=1e-4)
    p.add_argument('--critic-layernorm', action='store_true', help='LayerNorm after each hidden layer of the Q heads')
    p.add_argument('--stddev', type=float, default=0.2, help='exploration std inside the update')
    p.add_argument('--seconds', type=float, default=5.0, help='time the updates for this long')
    p.add_argument('--min-updates', type=int, default=3, help='time at least this many updates')
    p.add_argument('--json', action='store_true', help='print one JSON object')
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    learner, batch = Learner(a), fixed_batch(a)
    learner.update(*batch)  # warm-up: allocator, kernels
    n, t0 = 0, time.perf_counter()
    while n < a.min_updates or time.perf_counter() - t0 < a.seconds:
        learner.update(*batch)
        n += 1
    dt = time.perf_counter() - t0
    out = {'peer': 'pytorch', 'torch': torch.__version__, 'mode': a.mode, 'hidden': a.hidden, 'batch': a.batch,
           'critic_layernorm': a.critic_layernorm,
           'threads': a.threads, 'updates': n, 'seconds': dt, 'updates_per_s': n / dt, 'ms_per_update': 1e3 * dt / n}
    if a.json:
        print(json.dumps(out))
    else:
        print(f"pytorch {torch.__version__} {a.mode} hidden {a.hidden} batch {a.batch} threads {a.threads}: "
              f"{n / dt:.2f} updates/s ({n} updates in {dt:.2f} s)")
    return 0


if __name__ == '__main__':
    sys.exit(main())
