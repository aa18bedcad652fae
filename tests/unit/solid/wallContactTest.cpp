// The solid-wall contact's rule (solid/wallContact.H): a particle within dp
// of a wall particle is in contact with the wall's outward normal; in
// contact, only the component of a velocity or acceleration into the wall
// is removed.
#include "solid/wallContact.H"
#include <gtest/gtest.h>

using namespace sph;

namespace
{
const WallNoPenetration contact{real(0.01)};  // dp = 1 cm
}

TEST(WallContact, InContactOnlyCloserThanDp)
{
    const Vec3 away(0, 0, 3);  // sum_w (x_a - x_w) W_aw under a flat floor
    const Vec3 n = contact.contactNormal(away, real(0.0099));
    EXPECT_FLOAT_EQ(n.x, 0);
    EXPECT_FLOAT_EQ(n.y, 0);
    EXPECT_FLOAT_EQ(n.z, 1);  // unit length, pointing out of the wall
    const Vec3 none = contact.contactNormal(away, real(0.0101));
    EXPECT_EQ(norm(none), 0);
    EXPECT_EQ(norm(contact.contactNormal(Vec3(), real(0.001))), 0);  // no wall particle around
}

TEST(WallContact, RemovesOnlyTheComponentIntoTheWall)
{
    const Vec3 n = contact.contactNormal(Vec3(1, 0, 1), real(0.005));  // an edge: the bisector
    EXPECT_NEAR(norm(n), 1, 1e-6);
    const Vec3 into(2, 3, -4);  // (v.n) = -2/sqrt(2) < 0: into the wall
    const Vec3 kept = WallNoPenetration::constrain(into, n);
    EXPECT_NEAR(dot(kept, n), 0, 1e-6);
    EXPECT_NEAR(kept.y, 3, 1e-6);                        // along the edge: kept
    EXPECT_NEAR(kept.x - kept.z, into.x - into.z, 1e-6);  // along the wall, across the edge: kept
    const Vec3 away(1, -2, 0.5);                          // moving off the wall: unchanged
    const Vec3 same = WallNoPenetration::constrain(away, n);
    EXPECT_EQ(same.x, away.x);
    EXPECT_EQ(same.y, away.y);
    EXPECT_EQ(same.z, away.z);
    const Vec3 free = WallNoPenetration::constrain(into, Vec3());  // out of contact
    EXPECT_EQ(free.z, into.z);
}
