// rcssserver 15.0.1's physics: Player::dash/turn/turn_neck/kick, MPObject::_inc, Stadium::collisions, updateStamina.
#include "minisim/core/physics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace minisim::physics {
namespace {

/// |v| as rcssserver computes it (sqrt of the squared length).
inline double len(Vec2 v) { return std::sqrt(v.norm2()); }

constexpr double kEps = 1.0e-10;  // rcssserver EPS

Vec2 polar_rad(double len, double rad) { return {len * std::cos(rad), len * std::sin(rad)}; }

}  // namespace

double drand(std::mt19937_64& rng, double lo, double hi) {
  if (!(hi > lo)) return lo;
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

double dash_direction_deg(const ServerParams& sp, double dir_deg) {
  double dir = std::clamp(dir_deg, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= kEps) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
  return dir;
}

double dash_dir_rate(const ServerParams& sp, double dir_deg) {
  const double a = std::fabs(dir_deg);
  const double rate = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                               : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

void dash(PlayerState& p, const PlayerType& t, const ServerParams& sp, double power, double dir_deg) {
  power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  double dir = dash_direction_deg(sp, dir_deg);
  const bool back = power < 0.0;
  double need = back ? -2.0 * power : power;
  need = std::min(need, p.stamina + t.extra_stamina);
  p.stamina = std::max(0.0, p.stamina - need);
  power = back ? need / -2.0 : need;
  double eff = std::fabs(p.effort * power * dash_dir_rate(sp, dir) * t.dash_power_rate);
  if (p.pos.y < 0.0)
    eff /= (p.side == Side::kLeft ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team);
  if (back) dir += 180.0;
  p.accel += polar_rad(eff, (p.body_deg + dir) * std::numbers::pi / 180.0);
}

void turn(PlayerState& p, const PlayerType& t, const ServerParams& sp, double moment_deg, std::mt19937_64& rng) {
  const double randp = sp.player_rand * (p.side == Side::kLeft ? sp.prand_factor_l : sp.prand_factor_r);
  const double moment = std::clamp(moment_deg, sp.minmoment, sp.maxmoment);
  const double noise = 1.0 + drand(rng, -randp, randp);
  p.body_deg = rcss::protocol::normalize_deg(p.body_deg + noise * moment / (1.0 + t.inertia_moment * len(p.vel)));
}

void turn_neck(PlayerState& p, const ServerParams& sp, double moment_deg) {
  const double moment = std::clamp(moment_deg, sp.minneckmoment, sp.maxneckmoment);
  p.neck_deg = std::clamp(p.neck_deg + moment, sp.minneckang, sp.maxneckang);
}

bool ball_kickable(const PlayerState& p, const PlayerType& t, const ServerParams& sp, const BallState& b) {
  const double r = t.player_size + t.kickable_margin + sp.ball_size;
  return (b.pos - p.pos).norm2() < r * r;
}

double kick_effective_rate(const PlayerState& p, const PlayerType& t, const ServerParams& sp, const BallState& b) {
  const Vec2 rpos = b.pos - p.pos;
  const double dir_diff = rcss::protocol::angle_diff_deg(rpos.dir_deg(), p.body_deg);
  const double dist_ball = len(rpos) - t.player_size - sp.ball_size;
  return t.kick_power_rate * (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin);
}

bool kick(const PlayerState& p, const PlayerType& t, const ServerParams& sp, BallState& b, double power, double dir_deg,
          std::mt19937_64& rng) {
  if (!ball_kickable(p, t, sp, b)) return false;
  power = std::clamp(power, sp.minpower, sp.maxpower);
  const double dir = std::clamp(dir_deg, sp.minmoment, sp.maxmoment);
  const Vec2 rpos = b.pos - p.pos;
  const double dir_diff = rcss::protocol::angle_diff_deg(rpos.dir_deg(), p.body_deg);
  const double dist_ball = len(rpos) - t.player_size - sp.ball_size;
  const double eff = power * kick_effective_rate(p, t, sp, b);
  Vec2 accel = polar_rad(eff, (dir + p.body_deg) * std::numbers::pi / 180.0);
  const double pos_rate = 0.5 + 0.25 * (dir_diff / 180.0 + dist_ball / t.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (len(b.vel) / (sp.ball_speed_max * sp.ball_decay));
  const double kick_rand = t.kick_rand * (p.side == Side::kLeft ? sp.kick_rand_factor_l : sp.kick_rand_factor_r);
  const double max_rand = kick_rand * (power / sp.maxpower) * (pos_rate + speed_rate);
  const double noise_len = drand(rng, 0.0, max_rand);
  const double noise_dir = drand(rng, -std::numbers::pi, std::numbers::pi);
  accel += polar_rad(noise_len, noise_dir);
  b.accel += accel;
  return true;
}

void move_object(Vec2& pos, Vec2& vel, Vec2& accel, double accel_max, double speed_max, double rand, double decay,
                 std::mt19937_64& rng) {
  if (accel.x != 0.0 || accel.y != 0.0) {
    const double a = len(accel);
    if (a > accel_max) accel *= accel_max / a;
    vel += accel;
    const double s = len(vel);
    if (s > speed_max) vel *= speed_max / s;
  }
  // MPObject::noise: a vector of length U(0, rand |v|) in a direction U(-pi, pi) (not U(-r, r) per axis, which
  // rcssserver 15 has commented out: that one is wider, up to sqrt(2) rand |v| with twice the variance).
  const double maxrnd = rand * len(vel);
  if (maxrnd > 0.0) {
    const double r = drand(rng, 0.0, maxrnd);
    vel += polar_rad(r, drand(rng, -std::numbers::pi, std::numbers::pi));
  }
  pos += vel;
  vel *= decay;
  accel = {};
}

namespace {

// Where a and b go so that they no longer overlap, pushed apart around their midpoint (Stadium::calcCollisionPos).
std::pair<Vec2, Vec2> collision_pos(Vec2 apos, double asize, Vec2 bpos, double bsize, std::mt19937_64& rng) {
  const Vec2 mid = (apos + bpos) / 2.0;
  Vec2 mid2a = apos - mid;
  Vec2 mid2b = bpos - mid;
  const double half = (asize + bsize) / 2.0 + kEps;
  if (apos == bpos || (len(mid2a) < kEps && len(mid2b) < kEps)) {
    const double a_ang = drand(rng, -std::numbers::pi, std::numbers::pi);
    mid2a = polar_rad(half, a_ang);
    mid2b = -mid2a;
  } else {
    mid2a = mid2a * (half / len(mid2a));
    mid2b = mid2b * (half / len(mid2b));
  }
  Vec2 na = mid + mid2a, nb = mid + mid2b;
  const double d2 = (asize + bsize) * (asize + bsize);
  for (int count = 0; (na - nb).norm2() < d2 && count < 10; ++count) {
    mid2a *= 1.0001;
    mid2b *= 1.0001;
    na = mid + mid2a;
    nb = mid + mid2b;
  }
  return {na, nb};
}

/// The positions an object is sent to by the collisions of one pass (MPObject::collide), averaged at the pass's end.
struct CollisionTarget {
  Vec2 sum;
  int count = 0;
  void add(Vec2 p) {
    sum += p;
    ++count;
  }
  void move(Vec2& pos) const {
    if (count > 0) pos = sum / static_cast<double>(count);
  }
};

}  // namespace

// As Stadium::collisions: each pass finds every overlapping ball-player and player-player pair at the pass's starting
// positions, sends both objects of a pair apart, and moves each object to the mean of the positions its pairs sent
// it to (so a player touching two others is not separated from one and then pushed into the other).
void collisions(WorldState& w, const MatchParams& mp, std::mt19937_64& rng) {
  const ServerParams& sp = mp.server;
  const double bsize = sp.ball_size;
  std::vector<PlayerState>& ps = w.players;
  const std::size_t n = ps.size();
  bool ball_col = false;
  for (auto& p : ps) p.collided_ball = p.collided_player = false;
  std::uint32_t col_mask = 0;
  std::array<CollisionTarget, 22> targets{};  // add_player keeps n <= 22
  bool col = false;
  int max_loop = 10;
  do {
    col = false;
    CollisionTarget ball_target;
    for (std::size_t i = 0; i < n; ++i) targets[i] = {};
    for (std::size_t i = 0; i < n; ++i) {
      PlayerState& p = ps[i];
      if (!p.enabled) continue;
      const double psize = mp.types[static_cast<std::size_t>(p.type)].player_size;
      if ((w.ball.pos - p.pos).norm2() < (bsize + psize) * (bsize + psize)) {
        col = true;
        p.collided_ball = true;
        ball_col = true;
        col_mask |= 1u << i;
        if (w.play_mode == PlayMode::kPlayOn) {
          const auto [b, q] = collision_pos(w.ball.pos, bsize, p.pos, psize, rng);
          ball_target.add(b);
          targets[i].add(q);
        } else {
          Vec2 b2p;
          if (w.ball.pos == p.pos) {
            b2p = polar_rad(bsize + psize + kEps, drand(rng, -std::numbers::pi, std::numbers::pi));
          } else {
            b2p = p.pos - w.ball.pos;
            b2p = b2p * ((bsize + psize + kEps) / len(b2p));
          }
          ball_target.add(w.ball.pos);
          targets[i].add(w.ball.pos + b2p);
        }
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (!ps[i].enabled) continue;
      const double si = mp.types[static_cast<std::size_t>(ps[i].type)].player_size;
      for (std::size_t j = i + 1; j < n; ++j) {
        if (!ps[j].enabled) continue;
        const double sj = mp.types[static_cast<std::size_t>(ps[j].type)].player_size;
        if ((ps[i].pos - ps[j].pos).norm2() < (si + sj) * (si + sj)) {
          col = true;
          ps[i].collided_player = ps[j].collided_player = true;
          col_mask |= (1u << i) | (1u << j);
          const auto [a, b] = collision_pos(ps[i].pos, si, ps[j].pos, sj, rng);
          targets[i].add(a);
          targets[j].add(b);
        }
      }
    }
    ball_target.move(w.ball.pos);
    for (std::size_t i = 0; i < n; ++i) targets[i].move(ps[i].pos);
    --max_loop;
  } while (col && max_loop > 0);
  if (ball_col) w.ball.vel *= -0.1;
  for (std::size_t i = 0; i < n; ++i)
    if (col_mask & (1u << i)) ps[i].vel *= -0.1;
}

void update_stamina(PlayerState& p, const PlayerType& t, const ServerParams& sp) {
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > t.effort_min) p.effort -= sp.effort_dec;
    if (p.effort < t.effort_min) p.effort = t.effort_min;
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max) {
    if (p.effort < t.effort_max) {
      p.effort += sp.effort_inc;
      if (p.effort > t.effort_max) p.effort = t.effort_max;
    }
  }
  double inc = std::min(p.recovery * t.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0) {
    inc = std::min(inc, p.capacity);
    p.capacity = std::max(0.0, p.capacity - inc);
  }
  p.stamina += inc;
}

void recover_all(PlayerState& p, const PlayerType& t, const ServerParams& sp) {
  p.stamina = sp.stamina_max;
  p.recovery = sp.recover_init;
  p.effort = t.effort_max;
  p.capacity = sp.stamina_capacity;
}

}  // namespace minisim::physics
