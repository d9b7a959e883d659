#include "ompl_ip/geodesic/GeodesicFieldCache.h"

#include <map>
#include <mutex>
#include <tuple>

namespace
{
    /** One cached object and the lock its build holds, so that a second request for it waits for the first. */
    template <typename T>
    struct Entry
    {
        std::mutex build;
        std::weak_ptr<const T> value;
    };

    /** The entries of one kind by key, under one lock held only to find or drop an entry. */
    template <typename Key, typename T>
    class Entries
    {
    public:
        /** The object of \e key: the held one, or \e make()'s, built under the entry's own lock. */
        template <typename Make>
        std::shared_ptr<const T> get(const Key &key, const Make &make)
        {
            std::shared_ptr<Entry<T>> entry;
            {
                const std::lock_guard<std::mutex> lock(mutex_);
                prune();
                auto &slot = entries_[key];
                if (!slot)
                    slot = std::make_shared<Entry<T>>();
                entry = slot;
            }
            const std::lock_guard<std::mutex> lock(entry->build);
            if (std::shared_ptr<const T> held = entry->value.lock())
                return held;
            std::shared_ptr<const T> made = make();
            entry->value = made;
            return made;
        }

        /** How many entries someone holds. */
        std::size_t live()
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            prune();
            return entries_.size();
        }

    private:
        /** Drops the entries no one holds and no one is building (under mutex_). */
        void prune()
        {
            for (auto it = entries_.begin(); it != entries_.end();)
                if (it->second.use_count() == 1 && it->second->value.expired())
                    it = entries_.erase(it);
                else
                    ++it;
        }

        std::mutex mutex_;
        std::map<Key, std::shared_ptr<Entry<T>>> entries_;
    };

    /** A heat method's key: the scene object and every setting. The scene is known by its owner (a weak
        pointer), so that a scene created where a freed one was is another key even while a field keeps the old
        scene's heat method alive. */
    struct HeatKey
    {
        std::weak_ptr<const ompl_ip::Scene> scene;
        std::tuple<int, double, double, double, int> settings;

        bool operator<(const HeatKey &other) const
        {
            if (scene.owner_before(other.scene))
                return true;
            if (other.scene.owner_before(scene))
                return false;
            return settings < other.settings;
        }
    };

    /** A field's key: the heat method object and the goal. A field holds its heat method, so no other heat method
        takes that address while the entry lives; expired entries are dropped before every lookup. */
    using FieldKey = std::tuple<const void *, double, double, double>;

    Entries<HeatKey, ompl_ip::HeatMethodDistance> &heatMethods()
    {
        static Entries<HeatKey, ompl_ip::HeatMethodDistance> entries;
        return entries;
    }

    Entries<FieldKey, ompl_ip::GeodesicField> &fields()
    {
        static Entries<FieldKey, ompl_ip::GeodesicField> entries;
        return entries;
    }
}  // namespace

std::shared_ptr<const ompl_ip::HeatMethodDistance> ompl_ip::GeodesicFieldCache::heatMethod(
    const ScenePtr &scene, const HeatMethodSettings &settings)
{
    const HeatKey key{scene,
                      {settings.resolution, settings.timeFactor, settings.inflation, settings.margin,
                       static_cast<int>(settings.rasterization)}};
    return heatMethods().get(key, [&] { return std::make_shared<const HeatMethodDistance>(*scene, settings); });
}

ompl_ip::GeodesicFieldPtr ompl_ip::GeodesicFieldCache::field(const std::shared_ptr<const HeatMethodDistance> &heat,
                                                             const Eigen::Vector3d &goal,
                                                             const std::function<bool()> &interrupted)
{
    const FieldKey key{heat.get(), goal.x(), goal.y(), goal.z()};
    return fields().get(key, [&] { return std::make_shared<const GeodesicField>(heat, goal, interrupted); });
}

std::pair<std::size_t, std::size_t> ompl_ip::GeodesicFieldCache::liveEntries()
{
    return {heatMethods().live(), fields().live()};
}
