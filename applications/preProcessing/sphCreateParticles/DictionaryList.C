#include "DictionaryList.H"

#include "errors/FatalError.H"

#include <memory>

namespace scour::particles
{

namespace
{

class TokenParser
{
public:
    TokenParser(const std::vector<Token>& tokens, const Entry& entry)
        : tokens_(tokens), entry_(entry)
    {
    }

    bool atEnd() const { return at_ >= tokens_.size(); }
    const Token& peek() const
    {
        if (atEnd())
        {
            fail("unexpected end of the list", tokens_.empty() ? nullptr : &tokens_.back());
        }
        return tokens_[at_];
    }
    const Token& next()
    {
        const Token& t = peek();
        ++at_;
        return t;
    }
    [[noreturn]] void fail(const std::string& what, const Token* at) const
    {
        const std::string file = at && !at->file().empty() ? at->file() : entry_.file();
        const int line = at && at->line() > 0 ? at->line() : entry_.line();
        throw FatalIOError("in entry '" + entry_.keyword() + "': " + what, file, line,
                           entry_.keyword());
    }

    // Entries up to the matching '}' (already past the '{').
    void readBody(Dictionary& d)
    {
        for (;;)
        {
            const Token& key = next();
            if (key.isPunctuation('}'))
            {
                d.setEndLine(key.line());
                return;
            }
            if (!key.isWordOrString())
            {
                fail("expected a keyword or '}', found " + key.toString(), &key);
            }
            if (!atEnd() && peek().isPunctuation('{'))
            {
                const Token& open = next();
                auto sub = std::make_unique<Dictionary>(d.name() + "." + key.text());
                sub->setPos(open.pos());
                readBody(*sub);
                d.add(std::make_unique<Entry>(key.text(), false, std::move(sub), key.pos()));
                continue;
            }
            std::vector<Token> value;
            int depth = 0;
            for (;;)
            {
                const Token& t = next();
                if (depth == 0 && t.isPunctuation(';'))
                {
                    break;
                }
                if (t.isPunctuation('(') || t.isPunctuation('{'))
                {
                    ++depth;
                }
                else if (t.isPunctuation(')') || t.isPunctuation('}'))
                {
                    if (depth == 0)
                    {
                        fail("missing ';' after entry '" + key.text() + "'", &t);
                    }
                    --depth;
                }
                value.push_back(t);
            }
            d.add(std::make_unique<Entry>(key.text(), false, std::move(value), key.pos()));
        }
    }

private:
    const std::vector<Token>& tokens_;
    const Entry& entry_;
    std::size_t at_ = 0;
};

} // namespace

std::vector<NamedDictionary> readDictionaryList(const Dictionary& parent, const std::string& key)
{
    std::vector<NamedDictionary> out;
    const Entry& e = parent.lookupEntry(key);
    if (e.isDict())
    {
        const Dictionary& d = e.dict();
        for (std::size_t i = 0; i < d.size(); ++i)
        {
            const Entry& item = d.entry(i);
            if (!item.isDict())
            {
                throw FatalIOError("entry '" + item.keyword() + "' of '" + key +
                                       "' is not a dictionary",
                                   item.file(), item.line(), item.keyword());
            }
            out.push_back({item.keyword(), item.dict()});
        }
        return out;
    }
    TokenParser in(e.tokens(), e);
    const Token& open = in.next();
    if (!open.isPunctuation('('))
    {
        in.fail("expected a list '( name { ... } ... )', found " + open.toString(), &open);
    }
    for (;;)
    {
        const Token& name = in.next();
        if (name.isPunctuation(')'))
        {
            break;
        }
        if (!name.isWordOrString())
        {
            in.fail("expected a name and '{', found " + name.toString(), &name);
        }
        const Token& brace = in.next();
        if (!brace.isPunctuation('{'))
        {
            in.fail("expected '{' after '" + name.text() + "', found " + brace.toString(), &brace);
        }
        Dictionary d(parent.name() + "." + key + "." + name.text());
        d.setPos(brace.pos());
        in.readBody(d);
        out.push_back({name.text(), std::move(d)});
    }
    if (!in.atEnd())
    {
        in.fail("excess tokens after the list", &in.peek());
    }
    return out;
}

} // namespace scour::particles
